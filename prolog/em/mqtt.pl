:- module(mqtt,
          [ mqtt_subscriptions/1,     % -Filters
            mqtt_publication/2,       % +Action, -Code
            mqtt_declared/0
          ]).
/** <module> The application's MQTT declarations (issue 16, docs/mqtt.md)

An application that works in a team through an MQTT broker (`indigologd
--mqtt HOST:PORT`) declares, in module `user`:

    mqtt_subscribe(TopicFilter)
        every message on a topic TopicFilter matches (`team/calls`,
        `team/+/answers`, `team/#`) whose payload is one term that is an
        exogenous action of the domain enters the history, checked as a
        line of the exogenous port is (docs/exog-port.md);

    mqtt_action(Action, Topic, Payload)
        executing Action publishes Payload (as term text) on Topic; the
        clause may compute Topic and Payload from Action.

Topics and filters are atoms or strings (`'team/calls'`); a term such as
team/calls is taken as the text it prints as. Both predicates are
dynamic and multifile here, so an application without them is fine and
one with them loads without warnings.
*/

:- dynamic user:mqtt_subscribe/1, user:mqtt_action/3.
:- multifile user:mqtt_subscribe/1, user:mqtt_action/3.

%!  mqtt_subscriptions(-Filters:list(string)) is det.
%
%   The topic filters of the application's mqtt_subscribe/1 clauses, as
%   strings, each once, in their order. A filter that is a variable is
%   left out (the C++ side checks the rest).
mqtt_subscriptions(Filters) :-
    findall(Text,
            ( catch(user:mqtt_subscribe(Filter), _, fail),
              nonvar(Filter),
              topic_text(Filter, Text) ),
            Texts),
    list_to_set(Texts, Filters).

%!  mqtt_publication(+Action, -Code) is semidet.
%
%   Action is declared by mqtt_action/3: it runs on the device `mqtt` as
%   Code = mqtt_publish(Topic, Payload), Topic an atom. The first clause
%   that answers decides. Fails for every other action (cheaply: the
%   cycle asks this for every action it executes).
mqtt_publication(Action, mqtt_publish(Topic, Payload)) :-
    catch(user:mqtt_action(Action, Topic0, Payload), Error,
          ( print_message(error, Error), fail )),
    nonvar(Topic0),
    !,
    topic_text(Topic0, Text),
    atom_string(Topic, Text).

%!  mqtt_declared is semidet.
%
%   The application has an mqtt_subscribe/1 or mqtt_action/3 clause.
mqtt_declared :-
    (   clause(user:mqtt_subscribe(_), _)
    ;   clause(user:mqtt_action(_, _, _), _)
    ),
    !.

topic_text(Topic, Text) :-
    (   atom(Topic) -> atom_string(Topic, Text)
    ;   string(Topic) -> Text = Topic
    ;   format(string(Text), "~w", [Topic])
    ).
