/*  The team's answerer: the other agent of domains/team (see asker.pl).
    It hears questions on team/questions, answers each on team/answers with
    its square, and stops when the asker thanks it. Nothing but the broker
    connects the two: run each anywhere the broker is reachable.

        indigologd domains/team/answerer.pl --mqtt localhost:1883
*/

question(N) :- between(1, 3, N).

mqtt_subscribe('team/questions').
mqtt_action(reply(N), 'team/answers', answer(N, V)) :- V is N * N.

rel_fluent(asked(N)) :- question(N).
rel_fluent(replied(N)) :- question(N).
rel_fluent(thanked).

prim_action(reply(N)) :- question(N).
prim_action(A) :- exog_action(A).

exog_action(question(N)) :- question(N).
exog_action(thanks).

poss(reply(N), and(asked(N), neg(replied(N)))).
poss(A, true) :- exog_action(A).

causes_true(question(N), asked(N), true).
causes_true(reply(N), replied(N), true).
causes_true(thanks, thanked, true).

initially(asked(N), false) :- question(N).
initially(replied(N), false) :- question(N).
initially(thanked, false).

% Answer every question asked and not answered yet; wait when there is
% none; stop once thanked.
proc(main, prioritized_interrupts(
               [ interrupt(n, and(asked(n), neg(replied(n))), reply(n)),
                 interrupt(neg(thanked), wait) ])).
