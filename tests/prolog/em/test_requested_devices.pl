% requested_devices/3 reads the devices both generations of main files ask for.
:- use_module('../../../prolog/em/execution_info').
:- begin_tests(requested_devices).

cleanup :-
    forall(member(P, [load_device/3, load_devices/1]),
           ( abolish(user:P) -> true ; true )).

test(none, [setup(cleanup), cleanup(cleanup)]) :-
    requested_devices('127.0.0.1', 8000, []).

test(legacy, [setup(cleanup), cleanup(cleanup)]) :-
    assertz((user:load_device(Env, Command, [Host, Port]) :-
                 member(Env, [simulator, rcx]),
                 atomic_list_concat(['dev_', Env, ' host=', Host, ' port=', Port], Command))),
    requested_devices('127.0.0.1', 8000, Devices),
    Devices == [ device(simulator, legacy, 'dev_simulator host=127.0.0.1 port=8000'),
                 device(rcx, legacy, 'dev_rcx host=127.0.0.1 port=8000') ].

test(legacy_raising_clause_is_skipped, [setup(cleanup), cleanup(cleanup)]) :-
    assertz((user:load_device(broken, _, _) :- atom_length(_, _))),
    assertz(user:load_device(good, 'good_device', [_, _])),
    catch(requested_devices(h, 1, Devices), _, fail),
    Devices == [device(good, legacy, good_device)].

test(modern, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:load_devices([board, robot])),
    assertz((user:load_device(_, _:_, [pid(_)]) :- throw(must_not_run))),
    requested_devices('127.0.0.1', 8000, Devices),
    Devices == [device(board, modern, ''), device(robot, modern, '')].

test(modern_without_list, [setup(cleanup), cleanup(cleanup)]) :-
    assertz((user:load_device(board, _Host:_Port, [pid(_)]) :- throw(must_not_run))),
    requested_devices('127.0.0.1', 8000, Devices),
    Devices == [device(board, modern, '')].

test(launch, [setup(cleanup), cleanup(cleanup)]) :-
    assertz((user:load_device(sim, H:P, []) :- nb_setval(launched, H-P))),
    launch_device(sim, localhost, 9),
    nb_getval(launched, localhost-9).

:- end_tests(requested_devices).

% With the legacy layer loaded, standard names run indigologd's devices and
% a main file's own terminal (`xterm -e`) is taken off its command.
:- use_module('../../../prolog/legacy/devices').
:- begin_tests(requested_devices_with_legacy_layer).

cleanup :-
    forall(member(P, [load_device/3, load_devices/1]),
           ( abolish(user:P) -> true ; true )).

test(modern_standard_name, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:load_devices([simulator, robot])),
    assertz((user:load_device(_, _:_, [pid(_)]) :- throw(must_not_run))),
    requested_devices('127.0.0.1', 8000, [device(simulator, legacy, Command), Robot]),
    sub_atom(Command, _, _, 0, 'indigolog-simulator host=127.0.0.1 port=8000'),
    Robot == device(robot, modern, '').

test(legacy_terminal_removed, [setup(cleanup), cleanup(cleanup)]) :-
    assertz((user:load_device(dev, Command, [Host, Port]) :-
                 atomic_list_concat(['xterm -e "mydev host=', Host, ' port=', Port, '"'], Command))),
    requested_devices(h, 7, Devices),
    Devices == [device(dev, legacy, 'mydev host=h port=7')].

:- end_tests(requested_devices_with_legacy_layer).
