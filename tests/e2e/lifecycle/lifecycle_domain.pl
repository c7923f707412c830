% The domain of the lifecycle tests (tests/e2e/lifecycle/*.sh): counting
% ticks, a precondition that calls halt/0 or halt/1, one that reaches
% Prolog's halt from a module, and a search that would think for hours.
:- use_module(lifecycle_module, [module_halt/0]).
:- discontiguous prim_action/1.

prim_action(tick).
prim_action(stop_now).
prim_action(stop_with(_)).
prim_action(stop_in_module).
prim_action(left).
prim_action(right).
poss(tick, true).
poss(stop_now, halt).                   % halt/0 in a domain axiom
poss(stop_with(N), halt(N)).            % halt/1
poss(stop_in_module, module_halt).      % Prolog's own halt, from a module
poss(left, true).
poss(right, true).

exog_action(nudge).
prim_action(A) :- exog_action(A).

proc(count(0), []).
proc(count(N), [tick, count(M)]) :- N > 0, M is N - 1.

% A binary tree of plans 40 actions deep with no solution.
proc(choose(0), []).
proc(choose(N), [ndet(left, right), choose(M)]) :- N > 0, M is N - 1.
proc(think, [tick, search([choose(40), ?(false)])]).

proc(main, [tick, tick]).
