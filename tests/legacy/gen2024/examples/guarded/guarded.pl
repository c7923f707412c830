/*  The domain of the guarded example (see main.pl): a counter, a flag
    that stops a guarded loop, and a flag nobody gave a value.
*/
cache(_) :- fail.

rel_fluent(ready).                  % no initially/2: false, as the system read it
rel_fluent(go).
initially(go, true).
fun_fluent(count).
initially(count, 0).

prim_action(tick).
poss(tick, true).
causes_val(tick, count, N, N is count + 1).
prim_action(stop).
poss(stop, true).
causes_false(stop, go, true).
prim_action(say(_)).
poss(say(_), true).

proc(control(guard),
     [ if(ready, say(ready), say(not_ready)),
       gexec(ready, [tick, tick]),
       gexec(go, [tick, tick, stop, tick, tick]),
       say(count(count)) ]).

proc(control(closed), [ while(neg(ready), [tick, ?(count > 2), say(count)]) ]).
