:- use_module(library(plunit)).
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- use_module('../domains/cycle_sim').
:- ensure_loaded(toy_domain).

first_step(E, H, E1, H1) :-
    initializeDB,
    once(trans(E, H, E1, H1)).

:- begin_tests(time).

test(time_step, [true(H == [a])]) :- first_step(time(a, 1), [], _, H).
test(time_remainder_untimed, [true(E1 == [b])]) :- first_step(time([a, b], 1), [], E1, _).
test(time_limit, [fail]) :-
    initializeDB, trans(time(search([star(inc), ?(n < 0)]), 0.2), [], _, _).
test(ttime_every_step, [true(E1 == ttime([b], 1))]) :- first_step(ttime([a, b], 1), [], E1, _).
test(time_final) :- initializeDB, final(time([], 1), []), final(ttime([], 1), []).

:- end_tests(time).

:- begin_tests(simulated_and_system).

test(sim, [true(H == [sim(bump)])]) :- first_step(sim(bump), [], _, H).
test(sim_effects, [true(V == 10)]) :- initializeDB, eval(V is n, [sim(bump)], true).
test(sim_dropped_online, [true(A == [sim(bump), a])]) :-
    run_online([sim(bump), ?(n = 0), a], [], A, final).
test(wait, [true(H == [wait])]) :- first_step(wait, [], _, H).
test(abort, [true(H == [abort_exec])]) :- first_step(abort, [], _, H).
test(abort_online, [true(A-R == [a, abort_exec]-failed)]) :-
    run_online([a, abort, b], [], A, R).
test(abort_condition, [true(B == false)]) :-
    first_step(abort(door_open), [open_door], _, H),
    eval(door_open, H, B).
test(gexec_assume, [true(H == [e(door_open, true)])]) :-
    initializeDB, assume(door_open, true, [], H).
test(system_programs, [true(L == [stop_interrupts, halt_exec, abort_exec, break_exec,
                                  pause_exec, reset_exec, debug_exec, start_exec])]) :-
    initializeDB,
    findall(A, ( member(A, [stop_interrupts, halt_exec, abort_exec, break_exec,
                            pause_exec, reset_exec, debug_exec, start_exec]),
                 once(trans(A, [], [], [A])),
                 system_action(A) ), L).
test(halt_online, [true(A == [a, halt_exec])]) :- run_online([a, halt_exec, b], [], A, final).
test(debug_online, [true(A == [exog(debug), debug_exec, a, stop_interrupts])]) :-
    run_online(prioritized_interrupts([interrupt(neg(haveExecuted(a)), a)]),
               [exog([0-debug])], A, final).

:- end_tests(simulated_and_system).
