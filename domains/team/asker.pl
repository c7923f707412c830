/*  The team's asker: one of two agents that cooperate only through an
    MQTT broker (indigologd --mqtt HOST:PORT; docs/mqtt.md). In the legacy
    syntax (basic action theory, everything in module user).

    It asks three questions on team/questions, waits until each has its
    answer on team/answers, and thanks the answerer (who then stops too).
    Run with answerer.pl on the same broker:

        indigologd domains/team/answerer.pl --mqtt localhost:1883 &
        indigologd domains/team/asker.pl --mqtt localhost:1883
*/

question(N) :- between(1, 3, N).

% The team: what it hears and what it says.
mqtt_subscribe('team/answers').
mqtt_action(ask(N), 'team/questions', question(N)).
mqtt_action(thank, 'team/questions', thanks).

fun_fluent(answer(N)) :- question(N).
rel_fluent(asked(N)) :- question(N).

prim_action(ask(N)) :- question(N).
prim_action(thank).
prim_action(A) :- exog_action(A).

exog_action(answer(N, _)) :- question(N).

poss(ask(N), neg(asked(N))).
poss(thank, true).
poss(A, true) :- exog_action(A).

causes_true(ask(N), asked(N), true).
causes_val(answer(N, V), answer(N), V, true).

initially(answer(N), none) :- question(N).
initially(asked(N), false) :- question(N).

proc(unanswered, some(n, question, answer(n) = none)).

proc(main, [ ask(1), ask(2), ask(3),
             while(unanswered, wait),
             thank ]).
