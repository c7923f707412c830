% A handled debug/pause request is dropped from the history and from the
% projector's rolled database, so its system interrupt fires once.
:- use_module('../../../prolog/indigologd').

:- begin_tests(requests, [ setup(setup_domain),
                           cleanup((projector:set_roll_policy(default), projector:set_projector(bat))) ]).

setup_domain :-
    assertz(user:exog_action(debug)),
    assertz(user:prim_action(debug)).

request_rolled_past(Projector) :-
    projector:set_projector(Projector),
    projector:set_roll_policy(roll(0, 0, 0)),
    projector:initializeDB,
    projector:roll_db([debug], H),
    H == [].

test(dropped_from_history) :-
    indigologd:history_without([a, debug, b, debug], debug, H),
    H == [a, b].

test(bat_forgets_rolled_request) :-
    request_rolled_past(bat),
    projector:eval(haveExecuted(debug), [], true),
    indigologd:history_without([], debug, _),
    \+ projector:eval(haveExecuted(debug), [], true).

test(know_forgets_rolled_request) :-
    request_rolled_past(know),
    projector:eval(haveExecuted(debug), [], true),
    indigologd:history_without([], debug, _),
    \+ projector:eval(haveExecuted(debug), [], true).

test(other_actions_stay_executed) :-
    projector:set_projector(bat),
    projector:set_roll_policy(roll(0, 0, 0)),
    projector:initializeDB,
    projector:roll_db([debug, other], []),
    indigologd:history_without([], debug, _),
    projector:eval(haveExecuted(other), [], true).

:- end_tests(requests).
