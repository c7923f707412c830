/*  Main file of the elevator application, laid out as the 2024-25
    release wanted it (examples/elevator_sim/main.pl): the system comes in
    through config.pl's dir/2, the device is the standard simulator, and
    main/0 asks which control to run.

    Written for indigologd's tests.
*/

:- dir(indigolog, F), consult(F).
:- dir(eval_bat, F), consult(F).
:- [elevator].

% Where the environment manager listens.
em_address(localhost, 8000).

load_devices([simulator]).

% How the simulator was started: a terminal of its own running the
% device manager (indigologd runs its own simulator for this name).
load_device(simulator, Host:Port, [pid(PID)]) :-
    dir(dev_simulator, File),
    ARGS = ['-e', 'swipl', '-t', 'start', File, '--host', Host, '--port', Port],
    process_create(path(xterm), ARGS, [process(PID)]).

% Sensing actions are sent as sense(A); the rest as they are.
how_to_execute(Action, simulator, sense(Action)) :-
    sensing_action(Action, _), !.
how_to_execute(Action, simulator, Action).

% The simulator reports a call on floor N as button(N).
translate_exog(button(N), on(N)) :- !.
translate_exog(ActionCode, Action) :- actionNum(Action, ActionCode), !.
translate_exog(A, A).

translate_sensing(_, SensorValue, SensorValue).

actionNum(X, X).

main :-
    findall(C, proc(control(C), _), L),
    repeat,
    format("Controllers available: ~w~n", [L]),
    forall(nth1(I, L, C), format("~w. ~w~n", [I, C])),
    read(N),
    nth1(N, L, C),
    !,
    format("Executing controller: ~w~n", [C]),
    indigolog(control(C)).

:- set_option(log_level, 1).

:- initialization(main).
