:- use_module(library(plunit)).
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- use_module('../domains/cycle_sim').
:- ensure_loaded(toy_domain).

offline(E, Actions) :-
    initializeDB,
    once(do(E, [], H)),
    reverse(H, Actions).

online(E, Actions) :-
    run_online(E, [], Actions, final).

online(E, Options, Actions, Result) :-
    run_online(E, Options, Actions, Result).

:- begin_tests(conc).

test(left_first, [true(A == [a, b, c, inc])]) :- online(conc([a, b, c], inc), A).
test(right_when_left_blocked, [true(A == [inc, dec, a])]) :-
    online(conc([?(n > 0), dec, a], inc), A).
test(all_interleavings, [true(N == 6)]) :-
    initializeDB, findall(H, do(conc([a, b], [c, inc]), [], H), L), length(L, N).
test(final_needs_both, [fail]) :- initializeDB, final(conc([], a), []).
test(final_both) :- initializeDB, final(conc([], star(a)), []).
test(nested, [true(A == [a, b, inc, c])]) :-
    online(conc(conc(a, [?(n > 0), c]), conc(b, inc)), A).
test(nested_offline_backtracks, [true(A == [a, c, go(shop), b])]) :-
    offline([conc(a, conc([?(at = shop), b], [c, go(shop)])), ?(haveExecuted(b))], A).

:- end_tests(conc).

:- begin_tests(pconc).

test(priority, [true(A == [a, b, c])]) :- online(pconc([a, b], c), A).
test(low_when_high_blocked, [true(A == [inc, a])]) :- online(pconc([?(n > 0), a], inc), A).
test(high_resumes, [true(A == [inc, a, inc])]) :-
    online(pconc([?(n > 0), a], [inc, inc]), A).
test(nested_priority, [true(A == [c, a, go(shop), inc, b])]) :-
    online(pconc(pconc([?(n = 0), c], [?(at = shop), inc]), [a, go(shop), b]), A).
test(stuck, [true(R == failed)]) :-
    online(pconc([?(false)], a), [], _, R).
test(final) :- initializeDB, final(pconc([], []), []).

:- end_tests(pconc).

:- begin_tests(iconc_rconc_rrobin).

test(iconc_final) :- initializeDB, final(iconc(a), []).
test(iconc_steps, [true(L == [[a], [a, a]])]) :-
    initializeDB, findall(A, (ttrans(iconc(a), [], _, H, 2), H \== [], reverse(H, A)), L0), sort(L0, L).
test(rconc_two, [set(H == [[a], [b]])]) :- initializeDB, trans(rconc(a, b), [], _, H).
test(rconc_list, [set(H == [[a], [b], [c]])]) :- initializeDB, trans(rconc([a, b, c]), [], _, H).
test(rconc_final) :- initializeDB, final(rconc([[], star(a)]), []).
test(rrobin, [true(A == [a, c, b, inc])]) :- online(rrobin([[a, b], [c, inc]]), A).
test(rrobin_skips_blocked, [true(A == [a, inc, b, c])]) :-
    online(rrobin([[a, b], [?(n > 0), c], inc]), A).

:- end_tests(iconc_rconc_rrobin).

:- begin_tests(interrupts).

test(interrupt_fires, [true(A == [inc, inc, stop_interrupts])]) :-
    online(pconc(interrupt(n < 2, inc), stop_interrupts), A).
test(interrupt_not_final_while_running, [fail]) :-
    initializeDB, final(interrupt(n < 2, inc), []).
test(interrupt_final_after_stop) :-
    initializeDB, final(interrupt(n < 2, inc), [stop_interrupts]).
test(interrupt_var, [true(A == [go(shop), go(park), stop_interrupts])]) :-
    online(prioritized_interrupts([interrupt(x, and(loc(x), and(neg(x = home), neg(haveExecuted(go(x))))), go(x))]), A0),
    A = A0.
test(priorities, [true(A == [inc, inc, inc, a, stop_interrupts])]) :-
    online(prioritized_interrupts([ interrupt(n < 3, inc),
                                    interrupt(neg(haveExecuted(a)), a) ]), A).
test(higher_preempts, [true(A == [a, exog(bump), dec, dec, b, stop_interrupts])]) :-
    online(prioritized_interrupts([ interrupt(n > 8, [dec, dec]),
                                    interrupt(neg(haveExecuted(b)), [a, ?(n > 0), b]) ]),
           [exog([1-bump])], A, final).
test(system_halt, [true(A == [a, exog(halt), halt_exec])]) :-
    online(prioritized_interrupts([interrupt(true, a)]), [exog([1-halt])], A, final).
test(system_abort, [true(A-R == [a, exog(abort), abort_exec]-failed)]) :-
    online(prioritized_interrupts([interrupt(true, a)]), [exog([1-abort])], A, R).
test(system_before_program, [true(E1-H1 == E1-[halt_exec, halt])]) :-
    initializeDB, once(trans(prioritized_interrupts([interrupt(true, a)]), [halt], E1, H1)).
% An interrupt whose ground condition is false is passed over and kept as
% it is; once the condition holds, it moves first.
test(ground_condition_passed_over, [true(E1-H1 == interrupt(haveExecuted(a), b)-[c])]) :-
    initializeDB,
    once(trans(pconc(interrupt(haveExecuted(a), b), c), [], E1, H1)).
test(ground_condition_holds, [true(H1 == [b, a])]) :-
    initializeDB,
    once(trans(pconc(interrupt(haveExecuted(a), b), c), [a], _, H1)).
test(ground_condition_blocked, [fail]) :-
    initializeDB,
    trans(pconc(interrupt(haveExecuted(a), b), ?(false)), [], _, _).
test(stop_when_nothing, [true(A == [stop_interrupts])]) :-
    online(prioritized_interrupts([interrupt(false, a)]), A).
test(interrupts_running_after_stop, [fail]) :-
    initializeDB, eval(interrupts_running, [stop_interrupts], true).

:- end_tests(interrupts).

% executed_interrupts/3: the leading interrupts on executed actions (the
% system ones) as one group. Every step is the explicit pconc chain's
% step, whatever was executed, and the group is kept while none fires.
:- begin_tests(executed_interrupts).

% E with every group written out as the pconc chain it stands for, and
% every interrupt on a ground condition that has done its body, the loop
% [while(interrupts_running, if(C, X, ?(false)))], written as the
% interrupt(C, X) it steps as.
chained(E, E) :- var(E), !.
chained(executed_interrupts(Is, _, E2), E) :- !,
    chained(E2, C2), transfinal:interrupt_chain(Is, C2, E0), chained(E0, E).
chained([while(interrupts_running, if(C, X, ?(false)))], interrupt(C, X1)) :- ground(C), !,
    chained(X, X1).
chained(E, C) :- compound(E), !,
    E =.. [F|Args], maplist(chained, Args, Cs), C =.. [F|Cs].
chained(E, E).

% All steps of E at H, chained, in order.
steps(E, H, Steps) :-
    findall(C-H1, ( trans(E, H, E1, H1), chained(E1, C) ), Steps).

group_and_chain(L, Group, Chain) :-
    transfinal:interrupts_program(L, Group),
    transfinal:system_interrupts(S),
    findall(I, transfinal:system_interrupt(I), Extra),
    append([S, Extra, L], All),
    transfinal:foldr_pconc(All, Chain).

test(the_system_interrupts_are_grouped, [true(Is == S)]) :-
    group_and_chain([interrupt(true, a)], executed_interrupts(Is, _, _), _),
    transfinal:system_interrupts(S).
test(same_steps_as_the_chain, [forall(member(H, [[], [halt], [abort], [pause], [reset], [debug],
                                                   [a, halt], [b, debug, a], [stop_interrupts], [c, stop_interrupts]]))]) :-
    initializeDB,
    group_and_chain([interrupt(haveExecuted(c), b), interrupt(true, [a, c])], Group, Chain),
    steps(Group, H, S1),
    steps(Chain, H, S2),
    S1 == S2.
test(same_final_as_the_chain, [forall(member(H-L, [[]-[interrupt(false, a)], [stop_interrupts]-[interrupt(true, a)],
                                                    [halt]-[interrupt(false, a)]]))]) :-
    initializeDB,
    group_and_chain(L, Group, Chain),
    ( final(Group, H) -> F1 = true ; F1 = false ),
    ( final(Chain, H) -> F2 = true ; F2 = false ),
    F1 == F2.
test(kept_while_none_fires, [true(H1 == [a])]) :-
    initializeDB,
    group_and_chain([interrupt(true, a)], Group, _),
    once(trans(Group, [], E1, H1)),
    E1 = executed_interrupts(_, _, _).
% A system interrupt fired: the group is back once its body is done, and
% the steps that follow are still the chain's.
test(grouped_again_after_one_fired, [forall(member(A, [halt, abort, pause, reset, debug]))]) :-
    initializeDB,
    group_and_chain([interrupt(haveExecuted(c), b), interrupt(true, [a, c])], Group, Chain),
    once(trans(Group, [A], G1, H1)),
    once(trans(Chain, [A], C1, H1c)),
    assertion(H1 == H1c),
    assertion(G1 = executed_interrupts(_, _, _)),
    chained(G1, G1c), chained(C1, C1c),
    assertion(G1c == C1c),
    forall(member(H, [[c|H1], [a|H1], [debug|H1]]),
           ( steps(G1, H, S1), steps(C1, H, S2), assertion(S1 == S2) )).
% The online runs of the interrupts tests above, through the group.
test(halt_through_the_group, [true(A == [a, exog(halt), halt_exec])]) :-
    online(prioritized_interrupts([interrupt(true, a)]), [exog([1-halt])], A, final).

:- end_tests(executed_interrupts).

:- begin_tests(gexec_goal_atomic_sync).

test(gexec_final_with_body) :- initializeDB, final(gexec(n < 2, star(inc)), []).
test(gexec_first_step_assumed, [true(H == [inc])]) :-
    initializeDB, once(trans(gexec(n > 5, inc), [], _, H)).
test(gexec_stops, [true(A == [inc, inc])]) :- online(gexec(n < 2, while(true, inc)), A).
test(goal_success_final) :- initializeDB, final(goal(n = 0, a, false, b), []).
test(goal_runs, [true(A == [inc, inc])]) :- online(goal(n >= 2, while(true, inc), false, a), A).
test(goal_recovery, [true(A == [go(shop), go(park)])]) :-
    online(goal(false, [go(shop), a], at = shop, go(park)), A).
test(atomic_one_step, [true(E1-H1 == atomic([b])-[a])]) :-
    initializeDB, once(trans(atomic([?(true), ?(n = 0), a, b]), [], E1, H1)).
test(atomic_waits, [true(A == [inc, dec, a])]) :-
    online(conc(atomic([?(n > 0), dec]), [inc, a]), A).
test(interleaved_tests, [true(A == [inc, inc])]) :-
    offline(conc([?(n = 0), inc], [?(n = 0), inc]), A).
test(atomic_test_and_action_together, [fail]) :-
    offline(conc(atomic([?(n = 0), inc]), atomic([?(n = 0), inc])), _).
test(sync, [true(H == [a])]) :- initializeDB, once(trans(sync([ndet(a, b), [a, c]]), [], _, H)).
test(sync_fails, [fail]) :- initializeDB, trans(sync([a, b]), [], _, _).
test(sync_final) :- initializeDB, final(sync([[], star(a)]), []).

:- end_tests(gexec_goal_atomic_sync).
