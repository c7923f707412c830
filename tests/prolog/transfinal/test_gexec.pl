/*  plunit tests for gexec/2 (prolog/transfinal/congolog.pl) in the
    meanings of both legacy generations: the 2002-2015 one (the default:
    a fluent guard is assumed for the first step, recorded as e(C,true);
    abort(C) stops it) and the 2024-25 one (the guard must hold at every
    step, the first too), selected through transfinal:legacy_semantics/2.
*/
:- use_module(library(plunit)).
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- use_module('../domains/cycle_sim').
:- ensure_loaded(toy_domain).

online(E, Actions) :-
    run_online(E, [], Actions, _).

online(E, Actions, Result) :-
    run_online(E, [], Actions, Result).

with_generation(G, Goal) :-
    setup_call_cleanup(
        assertz(transfinal:legacy_semantics(gexec, G)),
        Goal,
        retractall(transfinal:legacy_semantics(gexec, _))).

:- begin_tests(gexec_2002).

% door_open is false initially: the first step assumes it (the entry the
% Delivery robot's gexec(startOrder, ...) relied on), then E runs while it
% holds: it does, by the assumption.
test(assumes_fluent_first, [true(A == [e(door_open, true), a, b, c])]) :-
    online(gexec(door_open, [a, b, c]), A).
% One entry per step: the assumption, then E's first step.
test(one_entry_per_step, [true(H1 == [e(door_open, true)])]) :-
    initializeDB,
    once(trans(gexec(door_open, [a, b]), [], E1, H1)),
    E1 = gexec_first(_, _, _, _).
test(first_step_then_run, [true(H2 == [a, e(door_open, true)])]) :-
    initializeDB,
    once(trans(gexec(door_open, [a, b]), [], E1, H1)),
    once(trans(E1, H1, E2, H2)),
    E2 = gexec2(door_open, _).
% abort(C) inside makes C false: E stops there, gexec ends.
test(abort_stops, [true(A-R == [e(door_open, true), a, e(door_open, false)]-final)]) :-
    online(gexec(door_open, [a, abort(door_open), b, c]), A, R).
% No first step for E: no assumption either.
test(no_step_no_assumption, [fail]) :-
    initializeDB,
    trans(gexec(door_open, blocked), [], _, _).
% An exogenous action between the two steps: E's first step is found again.
test(history_changed_between, [true(H2 == [a, bump, e(door_open, true)])]) :-
    initializeDB,
    once(trans(gexec(door_open, [a, b]), [], E1, H1)),
    once(trans(E1, [bump|H1], _, H2)).
% Under search (the Delivery robot's search([gexec(startOrder, ...)])):
% the plan holds the assumption, so a test on the guard later succeeds.
test(under_search, [true(A == [e(door_open, true), a, b])]) :-
    online(search([gexec(door_open, [a, ?(door_open), b])]), A).
% A guard that is no fluent is not assumed, nor checked for the first step.
test(condition_not_assumed, [true(A == [inc, inc])]) :-
    online(gexec(n < 2, while(true, inc)), A).

:- end_tests(gexec_2002).

:- begin_tests(gexec_2024).

% The 2024-25 gexec needs the guard at every step, the first too.
test(guard_false_no_step, [fail]) :-
    with_generation(gen2024, ( initializeDB, trans(gexec(door_open, a), [], _, _) )).
test(guard_false_final) :-
    with_generation(gen2024, ( initializeDB, final(gexec(door_open, a), []) )).
test(runs_while_guard, [true(A == [inc, inc])]) :-
    with_generation(gen2024, online(gexec(n < 2, while(true, inc)), A)).
test(guard_true_steps, [true(A == [open_door, a])]) :-
    with_generation(gen2024, online([open_door, gexec(door_open, [a])], A)).

:- end_tests(gexec_2024).
