:- use_module(library(plunit)).
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- use_module('../domains/cycle_sim').
:- ensure_loaded(toy_domain).

online(E, Options, Actions, Result) :-
    run_online(E, Options, Actions, Result).

door_open(peek, true).

:- begin_tests(search).

test(lookahead, [true(A-R == [go(park)]-final)]) :-
    online(search([ndet(go(shop), go(park)), ?(at = park)]), [], A, R).
test(without_search_fails, [true(R == failed)]) :-
    online([ndet(go(shop), go(park)), ?(at = park)], [], _, R).
test(follows_path, [true(A == [inc, inc, inc, a])]) :-
    online(search([star(inc), ?(n = 3), a]), [], A, final).
test(first_step_then_follow, [true(H1-F == [inc]-follow)]) :-
    initializeDB,
    once(trans(search([inc, inc]), [], E1, H1)),
    functor(E1, F, _).
test(no_plan, [true(R == failed)]) :-
    online(search([a, ?(false)]), [], _, R).
test(final_iff_program_final) :-
    initializeDB, final(search(star(a)), []), \+ final(search(a), []).
test(search_msg, [true(A == [b])]) :-
    online(search([ndet(a, b), ?(haveExecuted(b))], "no plan"), [], A, final).
test(depth_first_first_found, [true(A == [go(shop), go(park)])]) :-
    online(search([pi(x, locs, go(x)), pi(y, locs, go(y)), ?(at = park)]), [], A, final).

:- end_tests(search).

:- begin_tests(replanning).

test(exog_replans, [true(A == [inc, inc, exog(bump), a])]) :-
    online(search([while(n < 12, inc), a]), [exog([2-bump])], A, final).
test(without_exog, [true(N == 13)]) :-
    online(search([while(n < 12, inc), a]), [], A, final),
    length(A, N).
test(sensing_replans, [true(A == [peek, e(peek, true), a])]) :-
    online(search([peek, if(door_open, a, b)]), [sense(door_open)], A, final).
test(replan_can_fail, [true(R == failed)]) :-
    online(search([inc, inc, ?(n = 2)]), [exog([1-bump])], _, R).

:- end_tests(replanning).

:- begin_tests(commit).

test(commit_blocks_backtracking, [true(R == failed)]) :-
    online(search([ndet(a, b), commit, ?(haveExecuted(b))]), [], _, R).
test(no_commit_backtracks, [true(A == [b])]) :-
    online(search([ndet(a, b), ?(haveExecuted(b))]), [], A, final).
test(commit_keeps_later_choices, [true(A == [a, c])]) :-
    online(search([ndet(a, b), commit, ndet(b, c), ?(haveExecuted(c))]), [], A, final).
test(commit_outside_search, [true(E1-H1 == []-[])]) :-
    initializeDB, once(trans(commit, [], E1, H1)).

:- end_tests(commit).

:- begin_tests(searchn_rolling, [cleanup(set_roll_policy(default))]).

test(same_with_and_without_rolling, [true(A1 == A2)]) :-
    set_roll_policy(off),
    online(searchn([while(n < 5, inc), a], []), [exog([3-bump])], A1, final),
    set_roll_policy(roll(0, 0, 0)),
    online(searchn([while(n < 5, inc), a], []), [exog([3-bump])], A2, final).
test(path_survives_roll, [true(P0 == P1)]) :-
    set_roll_policy(roll(0, 0, 0)),
    initializeDB,
    once(trans(searchn([inc, inc, a], []), [], E1, H1)),
    E1 = follow(_, _, _, _, P0),
    roll_db(H1, H2),
    H2 == [],
    once(trans(E1, H2, E2, H3)),
    H3 == [inc],
    E2 = follow(_, _, 2, _, P1).
test(roll_then_exog_replans, [true(P1 > P0)]) :-
    set_roll_policy(roll(0, 0, 0)),
    initializeDB,
    once(trans(searchn([inc, inc, a], []), [], E1, H1)),
    E1 = follow(_, _, _, _, P0),
    roll_db(H1, H2),
    once(trans(E1, [bump|H2], E2, _)),
    E2 = follow(_, _, _, _, P1).
test(bad_options, [error(type_error(list, x))]) :-
    initializeDB, trans(searchn(a, x), [], _, _).

:- end_tests(searchn_rolling).
