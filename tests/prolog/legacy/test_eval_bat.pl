/*  plunit tests for prolog/legacy/lib/eval.pl under evalbat: what the
    legacy evaluators gave applications in `user` (domain/2, getdomain/2,
    rdomain/2, holds/2, now/1, currently/2), on our fixture
    tests/legacy/gen2002/Examples/EvalLang, loaded as the daemon loads it.
*/
:- use_module(library(plunit)).
:- use_module('../../../prolog/indigologd').

:- dynamic user:found/1.

load(App) :-
    atomic_list_concat(['tests/legacy/gen2002/Examples/', App], Dir),
    directory_files(Dir, _),
    atomic_list_concat([Dir, '/main_swi.pl'], Main),
    indigologd:load_application([Main], Errors),
    Errors == [],
    projector:initializeDB.

% The cycle calls trans/4 from C (frame level 1): a thread's goal is too.
step_in_thread(E, H) :-
    retractall(user:found(_)),
    thread_create(transfinal:next_step(E, H, _, _, _), T, []),  % as the cycle steps
    thread_join(T, Status),
    Status == true.

:- begin_tests(legacy_eval_bat, [setup(load('EvalLang'))]).

test(domain_in_user, [all(X == [1, 2, 3, 4])]) :- user:domain(X, fl).
test(domain_of_list, [all(X == [a, b])]) :- user:domain(X, [a, b]).
test(domain_in_declaration, [nondet]) :- user:floor(3), \+ user:floor(7).
test(getdomain, [true(L == [1, 2, 3, 4])]) :- user:getdomain(fl, L).
test(rdomain_permutes, [true(S == [1, 2, 3, 4])]) :-
    findall(X, user:rdomain(X, fl), L), msort(L, S).
test(holds_closed_world) :-
    user:holds(pos = 2, [up]),
    \+ user:holds(pos = 1, [up]).
test(holds_binds, [all(V == [2])]) :- user:holds(pos = V, [up]).
test(currently_is_database, [true(V == 1)]) :- user:currently(pos, V).
test(currently_no_value, [fail]) :- user:currently(door_open, _).
test(now_outside_a_step, [true(H == [])]) :- user:now(H).
% now/1 is the history the cycle steps at, seen from a Prolog predicate
% the condition calls (floor_now/1 of the fixture).
test(now_in_a_step, [true(N == 3)]) :-
    step_in_thread(pi(n, ?(and(floor_now(n), assertz(found(n))))), [up, up]),
    user:found(N).
% ...and not a hypothetical history a search explores below it.
test(now_under_search, [true(N == 1)]) :-
    step_in_thread(search([up, pi(n, ?(and(floor_now(n), assertz(found(n))))), note(x)]), []),
    user:found(N).
% A fluent with no initial value is false, its negation true.
test(missing_value_closed_world) :-
    \+ user:holds(door_open, []),
    user:holds(neg(door_open), []),
    user:holds(door_open, [open]).
test(libgraph_loaded, [nondet, true(P == [a, b, c])]) :-
    user:initially(map, G),
    user:path_graph_short(a, c, G, 5, P).

:- end_tests(legacy_eval_bat).

