% The command line's routing in action_route/3 (--route PATTERN=NAME and
% the only --device): routes first, in order, by subsumption; the default
% device only for an application without how_to_execute/3.
:- use_module('../../../prolog/em/execution_info').
:- begin_tests(cli_routes).

cleanup :-
    ( abolish(user:how_to_execute/3) -> true ; true ),
    retractall(execution_info:cli_route(_, _)),
    retractall(execution_info:cli_default_device(_)),
    retractall(execution_info:app_device(_, _, _)).

test(route_by_pattern_first_match, [setup(cleanup), cleanup(cleanup)]) :-
    add_cli_route(look(2), arm),
    add_cli_route(look(_), lamp),
    action_route(look(1), D1, C1), D1-C1 == lamp-look(1),
    action_route(look(2), D2, _), D2 == arm,
    action_route(move, D3, _), D3 == internal.

test(pattern_does_not_bind_the_action, [setup(cleanup), cleanup(cleanup)]) :-
    add_cli_route(go(_, same), arm),
    action_route(go(X, Y), D, C),
    D == internal, var(X), var(Y), C = go(_, _).

test(route_before_how_to_execute, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:how_to_execute(move, wheels, motor(move))),
    add_cli_route(move, arm),
    action_route(move, D, C),
    D-C == arm-move.

test(only_device_gets_everything_else, [setup(cleanup), cleanup(cleanup)]) :-
    set_cli_default_device(robot),
    add_cli_route(look(_), internal),
    action_route(move, D1, _), D1 == robot,
    action_route(look(1), D2, _), D2 == internal.

test(only_device_not_over_how_to_execute, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:how_to_execute(move, wheels, move)),
    set_cli_default_device(robot),
    action_route(move, D, _), D == wheels.

% routes_by_name/0: the cycle may ask action_route/3 once per name and
% arity only when no route looks at an action's arguments.
test(by_name_with_general_patterns, [setup(cleanup), cleanup(cleanup)]) :-
    add_cli_route(look(_), lamp),
    add_cli_route(move, arm),
    set_cli_default_device(robot),
    routes_by_name.
test(not_by_name_with_an_argument_pattern, [setup(cleanup), cleanup(cleanup), fail]) :-
    add_cli_route(look(2), arm),
    routes_by_name.
test(not_by_name_with_shared_variables, [setup(cleanup), cleanup(cleanup), fail]) :-
    add_cli_route(go(X, X), arm),
    routes_by_name.
test(not_by_name_with_how_to_execute, [setup(cleanup), cleanup(cleanup), fail]) :-
    assertz(user:how_to_execute(move, wheels, motor(move))),
    routes_by_name.
test(not_by_name_with_mqtt_actions, [setup(cleanup), cleanup((cleanup, retractall(user:mqtt_action(_, _, _)))), fail]) :-
    assertz(user:mqtt_action(say(X), team, X)),
    routes_by_name.
% What by name means: every action of a name routes where the first one did.
test(by_name_routes_agree, [setup(cleanup), cleanup(cleanup)]) :-
    add_cli_route(look(_), lamp),
    routes_by_name,
    forall(member(A-B, [look(1)-look(x), move-move, go(1, 2)-go(a, b)]),
           ( action_route(A, D, CA), action_route(B, D, CB), CA == A, CB == B )).

:- end_tests(cli_routes).
