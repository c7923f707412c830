:- use_module(library(plunit)).
:- use_module('../../../prolog/indigologd').
:- use_module('../../../prolog/check/check').
:- use_module('../../../prolog/check/why_failed').
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- ensure_loaded(mistakes_domain).

% why(+Proc, -Text): runs proc Proc online (final before trans, as the
% cycle does) to where it blocks and explains it.
why(Proc, Text) :-
    initializeDB,
    user:proc(Proc, E),
    run_to_block(E, [], E1, H1),
    explain_failure(E1, H1, Text).

% A step that raises (a term the transition system does not know) is a
% blocked configuration too: the cycle explains both.
run_to_block(E, H, E2, H2) :-
    (   \+ quiet(final(E, H)),
        quiet(once(trans(E, H, E1, H1)))
    ->  run_to_block(E1, H1, E2, H2)
    ;   E2 = E,
        H2 = H
    ).

quiet(Goal) :-
    catch(Goal, _, fail).

has(Text, Part) :-
    sub_string(Text, _, _, _, Part),
    !.

:- begin_tests(why_failed).

test(typo) :-
    why(typo, T),
    assertion(has(T, "blocked at giv(ann)")),
    assertion(has(T, "neither an action")),
    assertion(has(T, "did you mean give/1")).
test(missing_poss) :-
    initializeDB,
    explain_failure([brew], [], T),
    assertion(has(T, "blocked at brew")),
    assertion(has(T, "no poss/2 clause for brew/0")).
test(missing_prim_action) :-
    initializeDB,
    explain_failure([grind], [], T),
    assertion(has(T, "blocked at grind")),
    assertion(has(T, "no prim_action/1 clause for grind/0")).
test(pos_for_poss) :-
    initializeDB,
    explain_failure([pour], [], T),
    assertion(has(T, "no poss/2 clause for pour/0")),
    assertion(has(T, "did you mean poss/2")).
test(undefined_fluent) :-
    why(undefined_fluent, T),
    assertion(has(T, "delivered(ann) is not declared as a fluent")).
test(false_test_with_values) :-
    why(false_test, T),
    assertion(has(T, "blocked at ?(loc=office(bob))")),
    assertion(has(T, "loc = kitchen")).
test(false_precondition_with_values) :-
    why(false_poss, T),
    assertion(has(T, "precondition of give(ann) is false")),
    assertion(has(T, "holding = false")),
    assertion(has(T, "loc = kitchen")).
test(exogenous_not_executable) :-
    why(not_executable, T),
    assertion(has(T, "exogenous action")).
test(interrupt_loop) :-
    why(loop, T),
    assertion(has(T, "interrupt loop is not final")),
    assertion(has(T, "stop_interrupts")).
test(inside_procedure) :-
    why(nested, T),
    assertion(has(T, "blocked at give(bob) (in proc nested > deliver(ann))")
             ; has(T, "blocked at give(bob)")).
test(wrong_argument) :-
    why(wrong_argument, T),
    assertion(has(T, "prim_action/1 declares go/1, but not go(garage)")).
test(search_wrapper_stripped) :-
    initializeDB,
    E = follow([giv(ann)], [pick], 1, [], 0),
    explain_failure(E, [pick], T),
    assertion(\+ has(T, "follow")),
    assertion(has(T, "blocked at giv(ann)")).
test(search_without_plan) :-
    initializeDB,
    explain_failure(search([pick, give(bob)]), [], T),
    assertion(has(T, "search found no complete execution")).

:- end_tests(why_failed).
