% action_route/3: which device executes an action. Applications that ask
% for devices the 2002-2015 way get the old EM's rule: the first
% how_to_execute/3 clause whose device runs (compound names unify), else
% the simulator; our own bare domains keep `internal`.
:- use_module('../../../prolog/em/execution_info').
:- use_module('../../../prolog/legacy/devices').
:- begin_tests(routing).

cleanup :-
    forall(member(P, [load_device/3, load_devices/1, how_to_execute/3]),
           ( abolish(user:P) -> true ; true )),
    retractall(execution_info:app_device(_, _, _)).

legacy_devices(Envs) :-
    forall(member(E, Envs),
           assertz(user:load_device(E, cmd, [_, _]))),
    requested_devices('127.0.0.1', 8000, _).

test(bare_domain_internal, [setup(cleanup), cleanup(cleanup)]) :-
    action_route(up, D, C),
    D-C == internal-up.

test(bare_domain_first_clause, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:how_to_execute(up, lamp, code(up))),
    assertz(user:how_to_execute(up, other, up)),
    action_route(up, D, C),
    D-C == lamp-code(up).

test(bare_domain_compound_and_unbound_names, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:how_to_execute(up, clima07(_), up)),
    assertz(user:how_to_execute(down, _, down)),
    action_route(up, D1, _), D1 == clima07,
    action_route(down, D2, _), D2 == internal.

test(first_running_device, [setup(cleanup), cleanup(cleanup)]) :-
    legacy_devices([simulator]),
    assertz(user:how_to_execute(look(N), internet, ask(N))),
    assertz(user:how_to_execute(look(N), simulator, sim_look(N))),
    action_route(look(3), D, C),
    D-C == simulator-sim_look(3).

test(falls_back_to_the_simulator, [setup(cleanup), cleanup(cleanup)]) :-
    legacy_devices([simulator]),
    assertz(user:how_to_execute(up, rcx, motor(up))),
    assertz(user:how_to_execute(down, internet, down)),
    action_route(up, D1, C1), D1-C1 == simulator-up,
    action_route(down, D2, C2), D2-C2 == simulator-down,
    action_route(park, D3, C3), D3-C3 == simulator-park.     % no clause at all

test(the_running_one_wins_over_the_simulator, [setup(cleanup), cleanup(cleanup)]) :-
    legacy_devices([simulator, rcx]),
    assertz(user:how_to_execute(up, internet, up)),
    assertz(user:how_to_execute(up, rcx, motor(up))),
    action_route(up, D, C),
    D-C == rcx-motor(up).

test(compound_device_unifies, [setup(cleanup), cleanup(cleanup)]) :-
    legacy_devices([clima07([quiet, debug(0)]), messenger([quiet])]),
    requested_devices('127.0.0.1', 8000, Devices),
    Devices == [device(clima07, legacy, cmd), device(messenger, legacy, cmd)],
    assertz(user:how_to_execute(A, messenger(_), A) :- A = send(_)),
    assertz(user:how_to_execute(A, clima07(_), A)),
    action_route(move(up), D1, C1), D1-C1 == clima07-move(up),
    action_route(send(hi), D2, C2), D2-C2 == messenger-send(hi).

test(nothing_runs_for_it, [setup(cleanup), cleanup(cleanup)]) :-
    legacy_devices([rcx]),
    assertz(user:how_to_execute(up, internet, up)),
    action_route(up, D1, _), D1 == internet,             % not there: the EM fails it
    action_route(down, D2, _), D2 == internal.

test(modern_first_answer, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:load_devices([simulator])),
    assertz((user:load_device(_, _:_, []) :- true)),
    requested_devices('127.0.0.1', 8000, _),
    assertz(user:how_to_execute(up, robot, up)),
    action_route(up, D, _),
    D == robot.

:- end_tests(routing).
