% may_sense/0 through the projector: a domain that declares no sensing
% (no senses/5, senses/2 or, for know, senses/1) has no sensing action, so
% the cycle need not ask sensing/2 about each action it executes.
:- use_module(library(plunit)).
:- use_module('../../../prolog/eval/projector').

:- dynamic user:prim_action/1.
user:prim_action(tick).

:- begin_tests(may_sense, [cleanup(set_projector(bat))]).

test(bat_without_senses, [fail]) :-
    set_projector(bat),
    may_sense.
test(bat_without_senses_no_sensing_action, [fail]) :-
    set_projector(bat),
    sensing(tick, _).
test(know_without_senses, [fail]) :-
    set_projector(know),
    may_sense.
test(bat_with_senses2, [cleanup(abolish(user:senses/2))]) :-
    set_projector(bat),
    assertz(user:senses(look, door)),
    may_sense.

:- end_tests(may_sense).
