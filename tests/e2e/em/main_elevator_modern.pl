% A main file of the 2024-25 kind: load_devices/1 and a load_device/3 clause
% that starts the device itself with process_create/3. `simulator` is a
% standard name (indigologd runs its own indigolog-simulator); `board` is not,
% so the clause runs: it starts our 2024-25-style Prolog device manager.
:- consult('../../../domains/elevator/elevator').
:- use_module(library(process)).

load_devices([simulator, board]).

load_device(simulator, _Host:_Port, [pid(_)]) :-
    throw(error(must_not_run, simulator)).
load_device(board, Host:Port, [pid(PID)]) :-
    source_file(load_device(_, _, _), This),
    file_directory_name(This, Dir),
    atomic_list_concat([Dir, '/../../unit/em/devices/modern_device.pl'], Device),
    format(atom(P), '~w', [Port]),
    process_create(path(swipl), [Device, '--host', Host, '--port', P], [process(PID)]).

how_to_execute(look(N), board, look(N)).
how_to_execute(Action, simulator, Action) :- Action \= look(_).
