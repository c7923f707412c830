:- use_module(library(plunit)).
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- use_module('../domains/cycle_sim').
:- ensure_loaded(toy_domain).

% offline(+E, -Actions): the first complete execution of E, oldest first.
offline(E, Actions) :-
    initializeDB,
    once(do(E, [], H)),
    reverse(H, Actions).

% online(+E, -Actions): what the cycle does (commits to first steps).
online(E, Actions) :-
    run_online(E, [], Actions, final).

first_step(E, H, E1, H1) :-
    initializeDB,
    once(trans(E, H, E1, H1)).

:- begin_tests(empty_and_sequence).

test(empty_final) :- initializeDB, final([], []).
test(empty_no_step, [fail]) :- initializeDB, trans([], [], _, _).
test(sequence, [true(A == [a, b, c])]) :- offline([a, b, c], A).
test(nested_sequence, [true(A == [a, b, c])]) :- offline([[a], [[b], c]], A).
test(sequence_not_final, [fail]) :- initializeDB, final([a], []).
test(sequence_of_finals) :- initializeDB, final([[], star(a)], []).
test(final_first_skips, [true(A == [b])]) :- online([star(a, 2), b], A).
test(first_step_remainder, [true(E1-H1 == [b]-[a])]) :- first_step([a, b], [], E1, H1).

:- end_tests(empty_and_sequence).

:- begin_tests(primitive_actions).

test(action, [true(E1-H1 == []-[a])]) :- first_step(a, [], E1, H1).
test(impossible, [fail]) :- initializeDB, trans(blocked, [], _, _).
test(poss_condition, [fail]) :- initializeDB, trans(dec, [], _, _).
test(poss_after_effect, [true(H == [dec, inc])]) :- first_step(dec, [inc], _, H).
% No action and no program: an error naming it (test_unknown.pl has more).
test(not_an_action, [error(existence_error(program, no_such_thing))]) :-
    initializeDB, trans(no_such_thing, [], _, _).
test(calc_arg, [true(H == [go(shop)])]) :- first_step(go(target), [], _, H).
test(set_unset, [true(H == [unset(door_open), set(door_open)])]) :-
    offline([set(door_open), ?(door_open), unset(door_open), ?(neg(door_open))], A),
    reverse(A, H).

:- end_tests(primitive_actions).

:- begin_tests(tests).

test(test_true, [true(E1-H1 == []-[])]) :- first_step(?(n = 0), [], E1, H1).
test(test_false, [fail]) :- initializeDB, trans(?(n = 1), [], _, _).
test(test_not_final, [fail]) :- initializeDB, final(?(true), []).
test(test_binds, [true(A == [go(shop)])]) :- offline([?(X = shop), go(X)], A).
test(test_in_history, [true(H == [test(n = 0)])]) :- first_step(??(n = 0), [], _, H).
test(proc_in_condition, [true(A == [inc, inc, inc, a])]) :-
    offline([while(neg(big), inc), a], A).

:- end_tests(tests).

:- begin_tests(choice).

test(ndet_left_first, [true(A == [a])]) :- online(ndet(a, b), A).
test(ndet_backtracks, [true(A == [b, c])]) :- offline([ndet([a, blocked], b), c], A).
test(ndet_final) :- initializeDB, final(ndet(a, []), []).
test(wndet_left, [all(A == [[a]])]) :- initializeDB, trans(wndet(a, b), [], _, H), reverse(H, A).
test(wndet_right_when_left_blocked, [all(A == [[b]])]) :- initializeDB, trans(wndet(blocked, b), [], _, H), reverse(H, A).
test(wndet_final_needs_both, [fail]) :- initializeDB, final(wndet([], a), []).
test(rndet_both, [set(A == [[a], [b]])]) :- initializeDB, trans(rndet(a, b), [], _, A).

:- end_tests(choice).

:- begin_tests(conditionals).

test(if_then, [true(A == [a])]) :- offline(if(n = 0, a, b), A).
test(if_else, [true(A == [b])]) :- offline(if(n = 1, a, b), A).
test(if_no_else, [true(A == [])]) :- offline(if(n = 1, a), A).
test(if_final_else) :- initializeDB, final(if(n = 1, a), []).
test(if_decided_once, [true(E1 == [b])]) :-
    first_step(if(n = 0, [?(true), b], c), [], E1, _).
test(if_nonground_binds, [true(A-X == [a]-home)]) :-
    offline(if(at = X, [?(X == home), a], b), A).
test(if_nonground_else, [true(A == [b])]) :-
    offline([?(X = park), if(at = X, a, b)], A).
test(while, [true(A == [inc, inc, inc])]) :- offline(while(n < 3, inc), A).
test(while_final_when_false) :- initializeDB, final(while(n > 0, inc), []).
test(while_not_final, [fail]) :- initializeDB, final(while(n < 1, inc), []).
test(while_remainder, [true(E1 == [while(n < 3, inc)])]) :- first_step(while(n < 3, inc), [], E1, _).
test(procedure, [true(A == [a, a])]) :- offline(twice(a), A).
test(procedure_loop, [true(A == [inc, inc])]) :- offline(count_to(2), A).

:- end_tests(conditionals).

:- begin_tests(iteration).

test(star_final) :- initializeDB, final(star(a), []).
test(star_last_iteration_first, [true(E1 == [])]) :- first_step(star(a), [], E1, _).
test(star_again, [all(E1 == [[], [star(a)]])]) :- initializeDB, trans(star(a), [], E1, _).
test(star_bounded, [true(A == [inc, inc, b])]) :- offline([star(inc, 2), ?(n = 2), b], A).
test(star_bounded_limit, [fail]) :- offline([star(inc, 2), ?(n = 3)], _).
test(star_bounded_count, [true(L == [[], [a], [a, a]])]) :-
    initializeDB, findall(A, (ttrans(star(a, 2), [], E, H), final(E, H), reverse(H, A)), L0), sort(L0, L).
test(star_search, [true(A == [inc, inc, a])]) :- offline([star(inc), ?(n = 2), a], A).

:- end_tests(iteration).

:- begin_tests(pi).

test(pi_name, [true(A == [go(shop)])]) :- offline(pi(x, [?(x = shop), go(x)]), A).
test(pi_names_list, [true(A == [go(park), go(shop)])]) :-
    offline(pi([x, y], [?(x = park), ?(y = shop), go(x), go(y)]), A).
test(pi_domain_order, [true(A == [go(shop)])]) :- offline(pi(x, locs, go(x)), A).
test(pi_domain_list, [true(A == [go(park)])]) :- offline(pi(x, [park, shop], go(x)), A).
test(pi_generator, [true(A == [go(shop)])]) :- offline(pi(x, loc, go(x)), A).
test(pi_pair, [true(A == [go(shop)])]) :- offline(pi((x, locs), go(x)), A).
test(pi_random_all, [set(X == [park, shop])]) :-
    initializeDB, trans(pi(r(x), [shop, park], go(x)), [], _, [go(X)]).
test(rpi, [set(X == [park, shop])]) :- initializeDB, trans(rpi(x, [shop, park], go(x)), [], _, [go(X)]).
test(rpi_pair, [set(X == [park, shop])]) :- initializeDB, trans(rpi((x, [shop, park]), go(x)), [], _, [go(X)]).
test(rpi_list, [set(X == [park, shop])]) :- initializeDB, trans(rpi([(x, [shop, park])], go(x)), [], _, [go(X)]).
test(pi_backtrack_over_domain, [true(A == [go(park), a])]) :-
    offline(pi(x, locs, [go(x), ?(at = park), a]), A).
test(pi_final) :- initializeDB, final(pi(x, []), []).
test(for, [true(A == [go(shop), go(park)])]) :- offline(for(x, [shop, park], go(x)), A).
test(for_final_empty) :- initializeDB, final(for(x, [], go(x)), []).
test(subv, [true(T == f(X, g(X), y))]) :- subv(x, X, f(x, g(x), y), T).
test(subv_list, [true(T == f(X, Y))]) :- subv([x, y], [X, Y], f(x, y), T).

:- end_tests(pi).

:- begin_tests(closures).

test(ttrans_reflexive, [true(E-H == a-[])]) :- initializeDB, once(ttrans(a, [], E, H)).
test(ttrans_bounded, [true(L == [[], [a], [a, a]])]) :-
    initializeDB, findall(H, ttrans([a, a, a], [], _, H, 2), L0), sort(L0, L1),
    maplist(reverse, L1, L2), sort(L2, L).
test(trans_star, [nondet]) :- initializeDB, trans_star([a, b], [], [], [b, a]).
test(tfinal) :- initializeDB, tfinal([?(true), ?(true)], []).
test(tfinal_not_with_action, [fail]) :- initializeDB, tfinal([?(true), a], []).
test(do_all, [true(L == [[a], [b]])]) :- initializeDB, findall(H, do(ndet(a, b), [], H), L).

:- end_tests(closures).

% next_step/5, the cycle's one query per step: final first, else the
% first transition, else failure.
:- begin_tests(next_step).

test(final_first, [true(K == final)]) :-
    initializeDB,
    next_step(star(a), [], K, E1, H1),
    var(E1), var(H1).
test(first_transition, [true(K-H1 == trans-[a])]) :-
    initializeDB,
    next_step([a, b], [], K, _, H1).
test(the_same_as_trans, [true(E1-H1 == E2-H2)]) :-
    initializeDB,
    next_step([?(true), b, c], [], trans, E1, H1),
    once(trans([?(true), b, c], [], E2, H2)).
test(neither, [fail]) :-
    initializeDB,
    next_step([?(false), a], [], _, _, _).

:- end_tests(next_step).
