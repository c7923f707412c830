/*  plunit tests for prolog/legacy/lib/eval.pl under eval_know (holds/2 is
    "possibly true", currently/2 the possible values) and for rejects/5
    laws that speak of the value they reject (prolog/eval/know.pl), on our
    fixture tests/legacy/gen2002/Examples/KnowLang.
*/
:- use_module(library(plunit)).
:- use_module('../../../prolog/indigologd').

load(App) :-
    atomic_list_concat(['tests/legacy/gen2002/Examples/', App], Dir),
    directory_files(Dir, _),
    atomic_list_concat([Dir, '/main_swi.pl'], Main),
    indigologd:load_application([Main], Errors),
    Errors == [],
    projector:initializeDB.

:- begin_tests(legacy_eval_know, [setup(load('KnowLang'))]).

% holds/2 under eval_know is "possibly true".
test(holds_possibly, [true(L == [1, 3, 4, 5])]) :-
    findall(V, user:holds(treasure = V, []), L0), msort(L0, L).
test(holds_not_known, [nondet]) :-
    user:holds(treasure = 3, []),
    \+ projector:eval(treasure = 3, [], true).
test(currently_possible_values, [true(L == [1, 3, 4, 5])]) :-
    findall(V, user:currently(treasure, V), L0), msort(L0, L).
% rejects/5 with the rejected value in its condition: smelling at 2
% leaves the squares next to 2.
test(rejects_binds_value, [true(L == [1, 3])]) :-
    findall(V, user:holds(treasure = V, [e(smell, 1), smell]), L0), msort(L0, L).
test(rejects_twice_known) :-
    projector:eval(treasure = 1, [e(smell, 0), smell, right, right, e(smell, 1), smell], true).

:- end_tests(legacy_eval_know).
