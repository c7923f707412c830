% A tiny legacy-syntax domain for the command-line tests.
:- dynamic controller/1.
prim_fluent(door).
initially(door, closed).
prim_action(step).
prim_action(go_home).
prim_action(peek).
prim_action(stop).            % its precondition calls halt/0
prim_action(stop_with(_)).    % halt/1
poss(step, true).
poss(go_home, true).
poss(peek, true).
poss(stop, halt).
poss(stop_with(N), halt(N)).
senses(peek, door).

proc(main, mainControl(N)) :- controller(N), !.
proc(main, mainControl(1)).
proc(mainControl(1), [step, go_home]).
proc(mainControl(2), [go_home]).
proc(control(twice), [step, step]).
