:- use_module(library(plunit)).
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- use_module('../domains/cycle_sim').
:- ensure_loaded(toy_domain).

% A term that is no construct, no procedure and no action of the domain is
% an error naming it, wherever it is met.
unknown(Goal, T) :-
    initializeDB,
    catch((Goal, T = none), error(existence_error(program, T0), _), T = T0).

:- begin_tests(unknown_program).

test(trans_alone, [true(T == serchc(a))]) :- unknown(trans(serchc(a), [], _, _), T).
test(final_alone, [true(T == serchc(a))]) :- unknown(final(serchc(a), []), T).
test(in_sequence, [true(T == fly)]) :- unknown(do([a, fly], [], _), T).
% Under interrupts the interrupt is not skipped: the run stops with it.
test(under_interrupts, [true(T == gexec3(true, a))]) :-
    unknown(trans(prioritized_interrupts([interrupt(true, gexec3(true, a)),
                                          interrupt(true, a)]), [], _, _), T).
test(online, [true(T == ring_bell)]) :-
    catch(run_online([a, ring_bell], [], _, _), error(existence_error(program, T), _), true).
test(number, [error(type_error(program, 3))]) :- initializeDB, trans(3, [], _, _).

% What is legitimate still works: actions with values outside their
% domain just cannot be done, procedures, tests, system programs, sim,
% wait, exogenous actions (sim), set/unset.
test(action_out_of_domain, [fail]) :- initializeDB, trans(go(moon), [], _, _).
test(action_fluent_argument, [true(H == [go(shop)])]) :-
    initializeDB, once(trans(go(target), [], _, H)).
test(impossible_action, [fail]) :- initializeDB, trans(blocked, [], _, _).
test(proc, [true(H == [a, a])]) :- initializeDB, once(do(twice(a), [], H)).
test(proc_condition, [fail]) :- initializeDB, trans(?(big), [], _, _).
test(legit, [true(As == [a, sim(bump), wait, stop_interrupts])]) :-
    run_online([?(true), a, sim(bump), wait, stop_interrupts], [], As, _).
test(actions_not_final, [fail]) :- initializeDB, final(a, []).
test(final_of_proc) :- initializeDB, final(count_to(0), []).
test(set_unset, [true(H == [unset(door_open), set(door_open)])]) :-
    initializeDB, once(do([set(door_open), unset(door_open)], [], H)).
% Actions declared by a catch-all clause (prim_action(A) :- exog_action(A))
% are actions; nothing else is, for all such a clause.
test(catch_all_declaration, [true(H == [bump])]) :-
    initializeDB, once(trans(bump, [], _, H)).

% A declaration guarded on its argument (toy_domain's
% prim_action(step(N)) :- integer(N)) declares the action it accepts.
test(guarded_declaration, [true(H == [step(2)])]) :-
    initializeDB, once(trans(step(2), [], _, H)).

% The cycle's interrupt falling in a declaration (final/2 asks whether an
% action is one) ends the step; the name
% is not remembered for it, and is an action when the step is computed
% again.
test(interrupt_in_declaration, [true(H == [alarm(1)])]) :-
    initializeDB,
    b_setval(toy_interrupt_in_declaration, true),
    catch(\+ final(alarm(1), []), indigologd_interrupt(_), Interrupted = true),
    b_setval(toy_interrupt_in_declaration, false),
    assertion(Interrupted == true),
    assertion(\+ transfinal:known_functor(alarm, 1)),
    once(trans(alarm(1), [], _, H)).

:- end_tests(unknown_program).

