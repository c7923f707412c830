:- use_module(library(plunit)).
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- use_module('../domains/cycle_sim').
:- ensure_loaded(toy_domain).

% A conditional plan, the legacy transfinal-search way: sensing, then
% branch(door_open), then a choice that depends on it.
peek_then_choose([peek, branch(door_open), if(door_open, a, b)]).

:- begin_tests(searchc).

test(plan_branches, [true(E1-H1 == [peek, if(door_open, [a], [b])]-[])]) :-
    initializeDB,
    peek_then_choose(P),
    once(trans(searchc(P), [], E1, H1)).
test(plan_with_message, [true(E1 == [peek, if(door_open, [a], [b])])]) :-
    initializeDB,
    peek_then_choose(P),
    once(trans(searchc(P, 'looking'), [], E1, _)).
% The plan is the rest of the program: run online, the sensed value picks
% the branch.
test(online_open, [true(A-R == [peek, e(peek, true), a]-final)]) :-
    peek_then_choose(P),
    run_online(searchc(P), [sense([_, true]>>true)], A, R).
test(online_closed, [true(A-R == [peek, e(peek, false), b]-final)]) :-
    peek_then_choose(P),
    run_online(searchc(P), [sense([_, false]>>true)], A, R).
% A branch met inside a procedure and an if: the plan still splits there.
test(branch_nested, [true(E1 == [peek, if(door_open, [a], [c])])]) :-
    initializeDB,
    once(trans(searchc([peek, if(true, [branch(door_open)], []),
                        if(door_open, a, c)]), [], E1, _)).
% Both branches must have a plan: with no way to go on when the door is
% closed, there is no conditional plan.
test(every_branch_needs_a_plan, [fail]) :-
    initializeDB,
    trans(searchc([peek, branch(door_open), ?(door_open), a]), [], _, _).
% The expected plans of these tests are those the 2002-2015
% transfinal-search gives on the same domain and programs.
% ??(C) leaves ?(C) in the plan; simulated exogenous actions stay as sim.
test(sims_kept, [true(E1 == [sim(bump), a])]) :-
    initializeDB,
    once(trans(searchc([sim(bump), ?(n = 10), a]), [], E1, _)).
test(tests_kept, [true(E1 == [a, ?(n = 0)])]) :-
    initializeDB,
    once(trans(searchc([a, ??(n = 0)]), [], E1, _)).
% Our extension: the legacy planner had no plan when something followed
% a ?(C) it had kept (extendCPP/4 knew no ?(C)); here the plan goes on.
test(tests_then_more, [true(E1 == [?(n = 0), a])]) :-
    initializeDB,
    once(trans(searchc([??(n = 0), a]), [], E1, _)).
test(final, [true]) :- initializeDB, final(searchc([]), []), final(searchc([], m), []).
test(not_final, [fail]) :- initializeDB, final(searchc(a), []).
% Outside a plan, branch(P) is a step with no action.
test(branch_alone, [true(E1-H1 == []-[])]) :-
    initializeDB, once(trans(branch(door_open), [], E1, H1)).
% commit: when what follows it has no plan, searchc has none (no
% backtracking into an earlier choice).
test(commit, [fail]) :-
    initializeDB,
    trans(searchc([ndet(a, b), commit, ?(false)]), [], _, _).
test(no_commit_backtracks, [true(E1 == [b])]) :-
    initializeDB,
    once(trans(searchc([ndet(a, b), ?(haveExecuted(b))]), [], E1, _)).

:- end_tests(searchc).

:- begin_tests(legacy_constructs).

test(gexec2_steps_while_true, [true(H == [a])]) :-
    initializeDB, once(trans(gexec2(n = 0, [a, b]), [], E1, H)),
    E1 == gexec2(n = 0, [b]).
test(gexec2_blocked_when_false, [fail]) :-
    initializeDB, trans(gexec2(n = 1, [a, b]), [], _, _).
test(gexec2_final_when_false) :-
    initializeDB, final(gexec2(n = 1, [a, b]), []).
test(gexec2_final_when_done) :-
    initializeDB, final(gexec2(n = 0, []), []).
test(gexec2_online, [true(A-R == [inc, inc]-final)]) :-
    run_online(gexec2(n < 2, [inc, inc, inc]), [], A, R).
test(exogint, [true(E1-H == exogint([b], true)-[a])]) :-
    initializeDB, once(trans(exogint([a, b], true), [], E1, H)).
test(exogint_final) :- initializeDB, final(exogint([], true), []).
% No system interrupts: a halt request is an ordinary exogenous action.
test(pi_simple_no_system_interrupts, [true(A-R == [exog(halt), inc, stop_interrupts]-final)]) :-
    run_online(prioritized_interrupts_simple([interrupt(n = 0, inc)]), [exog([0-halt])], A, R).
test(pi_with_system_interrupts, [true(A-R == [exog(halt), halt_exec]-final)]) :-
    run_online(prioritized_interrupts([interrupt(n = 0, inc)]), [exog([0-halt])], A, R).
test(pi_simple_order, [true(A == [inc, inc, stop_interrupts])]) :-
    run_online(prioritized_interrupts_simple([interrupt(n = 1, inc), interrupt(n = 0, inc)]),
               [], A, final).
test(pi_simple_not_final, [fail]) :-
    initializeDB, final(prioritized_interrupts_simple([]), []).

:- end_tests(legacy_constructs).
