% The application's MQTT declarations (prolog/em/mqtt.pl): topic filters
% as strings, mqtt_action/3 actions routed to the device `mqtt` with the
% code mqtt_publish(Topic, Payload) before how_to_execute/3, and nothing
% for an application without them.
:- use_module('../../../prolog/em/execution_info').
:- use_module('../../../prolog/em/mqtt').
:- begin_tests(mqtt).

cleanup :-
    retractall(user:mqtt_subscribe(_)),
    retractall(user:mqtt_action(_, _, _)),
    ( abolish(user:how_to_execute/3) -> true ; true ),
    retractall(execution_info:cli_route(_, _)).

test(no_declarations, [setup(cleanup), cleanup(cleanup)]) :-
    mqtt_subscriptions(Filters), Filters == [],
    \+ mqtt_declared,
    action_route(ask(1), D, C), D-C == internal-ask(1).

test(subscriptions_as_strings_once_in_order, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:mqtt_subscribe('team/answers')),
    assertz(user:mqtt_subscribe("team/+/calls")),
    assertz(user:mqtt_subscribe(team/x)),
    assertz(user:mqtt_subscribe('team/answers')),
    assertz(user:mqtt_subscribe(_)),
    mqtt_subscriptions(Filters),
    Filters == ["team/answers", "team/+/calls", "team/x"],
    mqtt_declared.

test(action_routed_to_mqtt, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:mqtt_action(ask(N), 'team/questions', question(N))),
    assertz((user:mqtt_action(reply(N), "team/answers", answer(N, V)) :- V is N * N)),
    action_route(ask(2), D1, C1),
    D1-C1 == mqtt-mqtt_publish('team/questions', question(2)),
    action_route(reply(3), D2, C2),
    D2-C2 == mqtt-mqtt_publish('team/answers', answer(3, 9)),
    action_route(other, D3, _), D3 == internal,
    format(string(Text), "~q", [C1]),
    Text == "mqtt_publish('team/questions',question(2))".

test(before_how_to_execute_after_cli_routes, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:mqtt_action(ask(N), 'team/questions', question(N))),
    assertz(user:how_to_execute(ask(N), wheels, ask(N))),
    action_route(ask(1), D1, _), D1 == mqtt,
    add_cli_route(ask(_), arm),
    action_route(ask(1), D2, _), D2 == arm.

test(first_answer_only, [setup(cleanup), cleanup(cleanup)]) :-
    assertz(user:mqtt_action(say(X), 'a', X)),
    assertz(user:mqtt_action(say(X), 'b', X)),
    findall(C, action_route(say(hi), mqtt, C), Cs),
    Cs == [mqtt_publish(a, hi)].

:- end_tests(mqtt).
