/*  Main file of a 2024-25 application (config.pl's dir/2, the standard
    simulator device) whose domain has a fluent with no initial value and
    guards programs with gexec/2, which the 2024-25 system read its own
    way: the guard must hold at every step, the first too.

    Written for indigologd's tests.
*/

:- dir(indigolog, F), consult(F).
:- dir(eval_bat, F), consult(F).
:- [guarded].

em_address(localhost, 8012).

load_devices([simulator]).

load_device(simulator, Host:Port, [pid(PID)]) :-
    dir(dev_simulator, File),
    ARGS = ['-e', 'swipl', '-t', 'start', File, '--host', Host, '--port', Port],
    process_create(path(xterm), ARGS, [process(PID)]).

how_to_execute(Action, simulator, sense(Action)) :-
    sensing_action(Action, _), !.
how_to_execute(Action, simulator, Action).

translate_exog(A, A).
translate_sensing(_, SensorValue, SensorValue).

main :-
    findall(C, proc(control(C), _), L),
    format("Controllers available: ~w~n", [L]),
    read(C),
    indigolog(control(C)).
