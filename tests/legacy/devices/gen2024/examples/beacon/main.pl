/*  A 2024-25 main file (written for indigologd's tests) whose device is its
    own dev_gen device manager, ../../devices/dev_beacon.pl, started by its
    load_device/3 clause the way the 2024-25 examples start theirs.
    The domain is indigologd's elevator, controller 4.
*/
:- dir(indigolog, F), consult(F).
:- dir(eval_bat, F), consult(F).
:- consult('../../../../../../domains/elevator/elevator').

load_devices([beacon]).

load_device(beacon, Host:Port, [pid(PID)]) :-
        beacon_file(File),
        ARGS = ['-e', 'swipl', '-t', 'start', File, '--host', Host, '--port', Port],
        process_create(path(xterm), ARGS, [process(PID)]).

beacon_file(F) :- absolute_file_name('../../devices/dev_beacon.pl', F).

how_to_execute(Action, beacon, Action).
translate_exog(Code, Code).
translate_sensing(_, Outcome, Outcome).
