% A plain program (no interrupts): once `ping` has arrived, six actions,
% each after 0.4 s of thinking; a line that interrupted a step would cost
% that step.
:- discontiguous prim_action/1, poss/2.
prim_action(step(N)) :- integer(N).
poss(step(_), true).
exog_action(ping).
prim_action(ping).
poss(ping, true).

% Busy for S seconds (a step being computed).
spin(S) :- get_time(T0), repeat, get_time(T), T - T0 > S, !.

proc(think_then(A), [?(spin(0.4)), A]).
proc(main, [while(neg(haveExecuted(ping)), wait),
            think_then(step(1)), think_then(step(2)), think_then(step(3)),
            think_then(step(4)), think_then(step(5)), think_then(step(6))]).
