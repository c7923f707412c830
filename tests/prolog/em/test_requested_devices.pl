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
    assertz(user:load_devices([simulator, robot])),
    assertz((user:load_device(_, _:_, [pid(_)]) :- throw(must_not_run))),
    requested_devices('127.0.0.1', 8000, Devices),
    Devices == [device(simulator, modern, ''), device(robot, modern, '')].

test(modern_without_list, [setup(cleanup), cleanup(cleanup)]) :-
    assertz((user:load_device(simulator, _Host:_Port, [pid(_)]) :- throw(must_not_run))),
    requested_devices('127.0.0.1', 8000, Devices),
    Devices == [device(simulator, modern, '')].

test(launch, [setup(cleanup), cleanup(cleanup)]) :-
    assertz((user:load_device(sim, H:P, []) :- nb_setval(launched, H-P))),
    launch_device(sim, localhost, 9),
    nb_getval(launched, localhost-9).

:- end_tests(requested_devices).
