% The reaction benchmark's domain: a client sends ping(N) on the exogenous
% port and the agent answers with pong(N), an action of the device
% `pongdev` (tests/bench/reaction_device.cpp), which stamps when it gets it.
% pong(0) is the first action of every run (first_action_ms).
%
%   idle: between pings the agent waits (interrupt(true, wait)).
%   busy: between pings the agent is in a search that never ends (a tree
%         of plans 40 actions deep with no solution), which each ping aborts.
:- discontiguous prim_action/1, poss/2.
prim_action(pong(_)).
poss(pong(_), true).
prim_action(left).
prim_action(right).
poss(left, true).
poss(right, true).
exog_action(ping(_)).
prim_action(A) :- exog_action(A).

% The pings not answered yet, oldest first.
prim_fluent(unanswered).
initially(unanswered, []).
causes_val(ping(N), unanswered, Q, append(unanswered, [N], Q)).
causes_val(pong(N), unanswered, Q, delete(unanswered, N, Q)).
% (A Prolog goal: a `_` in the program term would stay bound by the first test.)
oldest([N|_], N).

proc(choose(0), []).
proc(choose(N), [ndet(left, right), choose(M)]) :- N > 0, M is N - 1.

proc(idle, [pong(0),
            prioritized_interrupts([interrupt(n, oldest(unanswered, n), pong(n)),
                                    interrupt(true, wait)])]).
proc(busy, [pong(0),
            prioritized_interrupts([interrupt(n, oldest(unanswered, n), pong(n)),
                                    interrupt(true, search([choose(40), ?(false)]))])]).
