% A small domain in the legacy syntax for the cycle's tests: two plain
% actions, one sensing action, exogenous events, and a goal that keeps a
% step busy for seconds (to be interrupted).
:- dynamic controller/1.

prim_fluent(count).
prim_fluent(seen).
initially(count, 0).
initially(seen, unknown).

prim_action(a).
prim_action(b).
prim_action(look).
prim_action(Act) :- exog_action(Act).
exog_action(e1).
exog_action(e2).
exog_action(halt).
exog_action(abort).
exog_action(debug).
exog_action(pause).

poss(a, true).
poss(b, true).
poss(look, true).

causes_val(a, count, N, N is count + 1).
senses(look, seen).

proc(main, [a, b]).

% Busy for up to S seconds, unless an exogenous event interrupts the step.
spin(S) :- get_time(T0), repeat, get_time(T), T - T0 > S, !.

% Exogenous actions with arguments, for the port's line check
% (exog_line_check_test.cpp).
:- discontiguous exog_action/1.
exog_action(ping(N)) :- integer(N).
exog_action(door(Room, State)) :- atom(Room), memberchk(State, [open, closed]).
exog_action(seen(_)).
exog_action(dynamic(_)).
exog_action(moved(_, _)).
exog_action(oops(_)) :- throw(error(domain_error(room, oops), _)).
