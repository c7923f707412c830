% An application whose first step calls a library predicate unqualified
% (delete/3, autoloaded from library(lists)) and then says whether the
% daemon's saved state had put SWI-Prolog's library index back for it
% (prolog/daemon/library_index.pl) instead of SWI reading INDEX.pl.
prim_action(say(_)).
poss(say(_), true).

index_from_state :- library_index:library_index_restored.

proc(main, [?(delete([a, b, a], a, [b])),
            if(index_from_state, say(restored), say(read))]).
