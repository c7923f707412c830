% The journal tests' domain: a counter the device steps, step(K) taking it
% from K to K+1. After a crash the journal asks seen(K) (journal_recover/2)
% whether step(K) reached the device. Port events note(X) are counted.
:- discontiguous prim_fluent/1, initially/2, prim_action/1, poss/2, causes_val/4.

prim_fluent(count).
initially(count, 0).
prim_fluent(notes).
initially(notes, 0).

prim_action(step(_)).
poss(step(_), true).
causes_val(step(K), count, V, V is K + 1).

prim_action(seen(_)).
poss(seen(_), true).
senses(seen(_)).

exog_action(note(_)).
prim_action(A) :- exog_action(A).
causes_val(note(_), notes, V, V is notes + 1).

% The same step, always the same action (compact_internal.sh: the rolled
% database stays small, as it does for most programs).
prim_action(tick).
poss(tick, true).
causes_val(tick, count, V, V is count + 1).

% rndet's two branches (the replay must choose as the run did).
prim_action(left(_)).
poss(left(_), true).
causes_val(left(K), count, V, V is K + 1).
prim_action(right(_)).
poss(right(_), true).
causes_val(right(K), count, V, V is K + 1).

journal_recover(step(K), seen(K)).
journal_recover(left(K), seen(K)).
journal_recover(right(K), seen(K)).

how_to_execute(A, counter, A).

proc(main, [while(count < 40, step(count)), debug_exec]).
