% The interrupt benchmark's domain: the program searches a binary tree of
% plans 40 actions deep that has no solution, so each step is a search that
% would take far longer than the run; every `tick` that arrives over the
% exogenous port aborts it, enters the history, and the search starts again.
:- discontiguous prim_action/1.
prim_action(left).
prim_action(right).
poss(left, true).
poss(right, true).
exog_action(tick).
prim_action(A) :- exog_action(A).

proc(choose(0), []).
proc(choose(N), [ndet(left, right), choose(M)]) :- N > 0, M is N - 1.

proc(main, search([choose(40), ?(false)])).
