% An agent that thinks for a very long time: its search explores a binary
% tree of plans 40 actions deep that has no solution. Only an exogenous
% `alarm` can change its mind, and only if it interrupts the search.
:- discontiguous prim_action/1.
prim_action(left).
prim_action(right).
prim_action(evacuate).
poss(left, true).
poss(right, true).
poss(evacuate, true).
exog_action(alarm).
exog_action(noise).
prim_action(A) :- exog_action(A).

proc(choose(0), []).
proc(choose(N), [ndet(left, right), choose(M)]) :- N > 0, M is N - 1.

proc(main, prioritized_interrupts(
               [ interrupt(haveExecuted(alarm), [evacuate, stop_interrupts]),
                 interrupt(true, search([choose(40), ?(false)]))
               ])).
