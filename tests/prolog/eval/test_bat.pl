:- use_module(library(plunit)).
:- use_module(library(random)).
:- use_module('../../../prolog/eval/projector').
:- ensure_loaded(bat_domain).

holds(C, H) :- initializeDB, eval(C, H, true).

:- begin_tests(regression).

test(initial) :- holds(count = 0, []).
test(effects, [true(V == 2)]) :- holds(V = count, [tick, tick]).
test(goal_binds, [true(V == 3)]) :- holds(V is count + 1, [tick, tick]).
test(unaffected) :- holds(pos(r2) = base, [move(r1, kitchen)]).
test(affected) :- holds(pos(r1) = kitchen, [move(r1, kitchen)]).
test(latest_wins) :- holds(pos(r1) = hall, [move(r1, hall), move(r1, kitchen)]).
test(general_effect) :- holds(pos(r1) = base, [reset_all, move(r1, kitchen)]).
test(after_general_effect) :- holds(pos(r1) = kitchen, [move(r1, kitchen), reset_all]).
test(relational) :- holds(holding(box), [pick(box)]), \+ holds(holding(box), [drop(box), pick(box)]).
test(fluent_inside_fluent) :- holds(pos(favourite) = kitchen, [move(r2, kitchen)]).
test(false_value, [true(B == false)]) :- initializeDB, eval(count = 1, [], B).
test(nondeterministic_fluent, [all(R == [r1, r2])]) :- holds(pos(R) = base, []).
% A fluent with no value is false (closed world), as the legacy
% evaluators had it; neg of it holds.
test(no_value_is_false) :- \+ holds(mood = happy, []), holds(neg(mood = happy), []).
test(unbound_condition, [error(instantiation_error)]) :- holds(_, []).
test(plain_goal) :- holds(member(x, [x]), []).
test(set_unset) :- holds(light_on, [set(light_on)]), \+ holds(light_on, [unset(light_on), set(light_on)]).
test(sim_has_effects, [true(V == 1)]) :- holds(V = count, [sim(tick)]).

:- end_tests(regression).

:- begin_tests(connectives).

test(and) :- holds(and(count = 0, pos(r1) = base), []).
test(or) :- holds(or(count = 5, pos(r1) = base), []).
test(neg) :- holds(neg(count = 5), []).
test(impl, [nondet]) :- holds(impl(count = 5, false), []), \+ holds(impl(true, false), []).
test(equiv, [nondet]) :- holds(equiv(count = 5, false), []), \+ holds(equiv(true, false), []).
test(prolog_connectives, [nondet]) :- holds((count = 0, \+ count = 1 ; false), []).
test(proc_abbreviation) :- holds(busy, [tick, tick, tick]), \+ holds(busy, [tick]).
test(proc_inside_connective) :- holds(and(neg(busy), true), []).
test(some_name, [true(X == 1)]) :- holds(some(x, x is count + 1), [] ), X = 1.
test(some_list_domain) :- holds(some(o, objs, holding(o)), [pick(ball)]).
test(some_pair) :- holds(some((o, [box, ball]), holding(o)), [pick(ball)]).
test(some_generator) :- holds(some(r, robot, pos(r) = kitchen), [move(r2, kitchen)]).
test(some_none, [fail]) :- holds(some(o, objs, holding(o)), []).
test(some_several, [nondet]) :- holds(some([(r, robot), (o, objs)], and(pos(r) = hall, holding(o))), [pick(box), move(r2, hall)]).
test(all) :- holds(all(o, objs, neg(holding(o))), []).
test(all_fails, [fail]) :- holds(all((o, objs), neg(holding(o))), [pick(box)]).
test(interrupts_running) :- holds(interrupts_running, [tick]), \+ holds(interrupts_running, [stop_interrupts]).
test(have_executed) :- holds(haveExecuted(tick), [move(r1, a), tick]), \+ holds(haveExecuted(tick), [move(r1, a)]).
test(have_executed_binds, [all(P == [b, a])]) :- holds(haveExecuted(move(r1, P)), [move(r1, b), move(r1, a)]).

:- end_tests(connectives).

:- begin_tests(sensing).

test(sensing_action_senses2, [true(O == [])]) :- sensing(sense_pos(r1), O).
test(sensing_action_senses5, [true(O == [no, yes])]) :- sensing(check_light, O).
test(not_sensing, [fail]) :- sensing(tick, _).
test(may_sense) :- may_sense.
test(handle_sensing, [true(H == [e(sense_pos(r1), kitchen), sense_pos(r1)])]) :-
    initializeDB, handle_sensing(sense_pos(r1), [sense_pos(r1)], kitchen, H).
test(outcome_sets_fluent) :- holds(pos(r1) = kitchen, [e(sense_pos(r1), kitchen), sense_pos(r1)]).
test(senses5_outcome) :- holds(light_on, [e(check_light, yes), check_light]),
    \+ holds(light_on, [e(check_light, no), check_light]).
test(sensed, [true(S == kitchen)]) :- initializeDB, sensed(sense_pos(r1), S, [tick, e(sense_pos(r1), kitchen), sense_pos(r1)]).
test(sensed_most_recent, [true(S == hall)]) :-
    initializeDB, sensed(sense_pos(r1), S, [e(sense_pos(r1), hall), sense_pos(r1), e(sense_pos(r1), kitchen), sense_pos(r1)]).
test(forget_unknown) :- \+ holds(kwhether(pos(r1)), [blur(r1)]), holds(kwhether(pos(r1)), []).
test(forget_condition_false, [fail]) :- holds(pos(r1) = base, [blur(r1)]).
test(sense_after_forget) :- holds(kwhether(pos(r1)), [e(sense_pos(r1), hall), sense_pos(r1), blur(r1)]).
test(know) :- holds(know(pos(r1) = base), []), \+ holds(know(pos(r1) = base), [blur(r1)]).
test(kwhether_condition) :- holds(kwhether(pos(r2) = base), [blur(r1)]).

:- end_tests(sensing).

:- begin_tests(tools).

test(calc_arg, [true(A == move(r1, base))]) :- initializeDB, calc_arg(move(r1, pos(r2)), A, []).
test(calc_arg_atom, [true(A == tick)]) :- initializeDB, calc_arg(tick, A, []).
test(domain_list, [all(X == [a, b])]) :- domain(X, [a, b]).
test(domain_named_list, [all(X == [box, ball])]) :- domain(X, objs).
test(domain_generator, [true(L == [r1, r2])]) :- getdomain(robot, L).
test(domain_compound_generator, [true(L == [1, 2, 3])]) :- getdomain(between(1, 3), L).
test(before) :- before([a], [b, a]), \+ before([c], [b, a]).
test(assume) :- initializeDB, assume(light_on, true, [], H), eval(light_on, H, true).
test(system_actions) :- forall(member(A, [e(x, y), stop_interrupts, sim(a), wait, halt_exec, abort_exec,
                                          break_exec, pause_exec, reset_exec, debug_exec, start_exec, test(c)]),
                               system_action(A)),
                        \+ system_action(tick).
test(debug_snapshot) :-
    initializeDB, debug_snapshot([tick, blur(r1)], Pairs),
    memberchk(count-1, Pairs), memberchk(pos(r1)-unknown, Pairs), memberchk(holding(box)-false, Pairs),
    memberchk(mood-unknown, Pairs).
test(projector_is_bat, [true(P == bat)]) :- current_projector(P).
test(set_projector_bat) :- set_projector(bat), current_projector(bat).
test(set_projector_missing, [error(_)]) :- set_projector(no_such_projector).
test(switch_to_know_and_back, [true(P1-P2 == know-bat)]) :-
    set_projector(know), current_projector(P1),
    set_projector(bat), current_projector(P2).

:- end_tests(tools).

:- begin_tests(caching).

test(cached_value, [true(V1-V2 == 22-22)]) :-
    initializeDB, H = [heat, heat],
    eval(V1 = temp, H, true), eval(V2 = temp, H, true).
test(cache_used) :-
    initializeDB, eval(_ = temp, [heat, tick, heat], true),
    once(bat:cached_val(temp, _, _, _)).
test(cache_longer_history, [true(V == 23)]) :-
    initializeDB, eval(_ = temp, [heat, heat], true), eval(V = temp, [heat, tick, heat, heat], true).
test(cache_cleared_by_roll, [true(V == 22)]) :-
    initializeDB, eval(_ = temp, [heat, heat], true),
    set_roll_policy(roll(0, 0, 0)), roll_db([heat, heat], H), set_roll_policy(default),
    \+ bat:cached_val(_, _, _, _),
    eval(V = temp, H, true).

:- end_tests(caching).

:- begin_tests(progression, [cleanup((set_roll_policy(default), retractall(user:roll_parameters(_, _, _))))]).

test(default_policy, [true(P == roll(0, 20, 0))]) :- set_roll_policy(default), initializeDB, bat:roll_policy(P).
test(must_can_roll) :-
    set_roll_policy(roll(2, 4, 1)), initializeDB,
    must_roll([a, b, c, d, e]), \+ must_roll([a, b, c, d]),
    can_roll([a, b, c]), \+ can_roll([a, b]).
test(off, [fail]) :- set_roll_policy(off), initializeDB, must_roll([a, b, c]).
test(off_roll_keeps, [true(H == [tick, tick])]) :- set_roll_policy(off), initializeDB, roll_db([tick, tick], H).
test(keeps_last_n, [true(H1-V == [tick, tick]-4)]) :-
    set_roll_policy(roll(0, 0, 2)), initializeDB,
    roll_db([tick, tick, tick, tick], H1), eval(V = count, H1, true).
test(domain_parameters) :-
    set_roll_policy(default), assertz(user:roll_parameters(1, 2, 0)), initializeDB,
    must_roll([a, b, c]), \+ must_roll([a, b]), can_roll([a, b]),
    retractall(user:roll_parameters(_, _, _)).
test(cli_overrides_domain) :-
    assertz(user:roll_parameters(1, 2, 0)), set_roll_policy(roll(5, 9, 0)), initializeDB,
    \+ must_roll([a, b, c]),
    retractall(user:roll_parameters(_, _, _)).
test(bad_policy, [error(domain_error(roll_policy, sometimes))]) :- set_roll_policy(sometimes).
test(bad_numbers, [error(type_error(_, a))]) :- set_roll_policy(roll(a, 1, 1)).
test(have_executed_after_roll) :-
    set_roll_policy(roll(0, 0, 0)), initializeDB, roll_db([tick, move(r1, x)], H),
    H == [], eval(haveExecuted(move(r1, x)), H, true), eval(haveExecuted(tick), H, true),
    \+ eval(haveExecuted(pick(box)), H, true).
test(have_executed_order_after_roll, [true(L1 == L2)]) :-
    H = [move(r1, a), move(r1, b), tick, move(r1, a), move(r1, c)],
    set_roll_policy(off), initializeDB,
    findall(P, eval(haveExecuted(move(r1, P)), H, true), L0), list_to_set(L0, L1),
    set_roll_policy(roll(0, 0, 1)), initializeDB, roll_db(H, H1),
    findall(P, eval(haveExecuted(move(r1, P)), H1, true), L3), list_to_set(L3, L2).
test(sensed_after_roll, [true(S == kitchen)]) :-
    set_roll_policy(roll(0, 0, 0)), initializeDB,
    roll_db([e(sense_pos(r1), kitchen), sense_pos(r1)], H), sensed(sense_pos(r1), S, H).
test(stop_interrupts_after_roll, [fail]) :-
    set_roll_policy(roll(0, 0, 0)), initializeDB,
    roll_db([stop_interrupts, tick], H), eval(interrupts_running, H, true).
test(interrupts_running_again) :-
    set_roll_policy(roll(0, 0, 0)), initializeDB,
    roll_db([stop_interrupts, tick], H), roll_db([tick|H], H1), eval(interrupts_running, H1, true).
test(forget_after_roll) :-
    set_roll_policy(roll(0, 0, 0)), initializeDB,
    roll_db([blur(r1)], H), \+ eval(kwhether(pos(r1)), H, true).
test(general_effect_after_roll, [true(P1-P2 == base-hall)]) :-
    set_roll_policy(roll(0, 0, 0)), initializeDB,
    roll_db([reset_all, move(r2, kitchen), move(r1, kitchen)], H),
    roll_db([move(r2, hall)|H], H2),
    eval(P1 = pos(r1), H2, true), eval(P2 = pos(r2), H2, true).
test(history_position, [true(P1-P2 == 3-4)]) :-
    set_roll_policy(roll(0, 0, 1)), initializeDB,
    history_position([tick, tick, tick], P1),
    roll_db([tick, tick, tick], H), H = [_], history_position([tick|H], P2).
test(reinitialize_forgets_rolls, [true(V == 0)]) :-
    set_roll_policy(roll(0, 0, 0)), initializeDB, roll_db([tick], _), initializeDB,
    eval(V = count, [], true).

% The same random run, with and without rolling, sees the same values.
test(equivalence, [true(S1 == S2)]) :-
    random_run(off, S1),
    random_run(roll(0, 0, 0), S2).
test(equivalence_keep, [true(S1 == S2)]) :-
    random_run(off, S1),
    random_run(roll(3, 5, 2), S2).
% Rolled one or two actions at a time, and in the default batches: ground
% values kept by hash (db_gval/3) until a general effect (reset_all) moves
% them all to db_val/2, the same values.
test(equivalence_incremental, [true(S1 == S2)]) :-
    random_run(off, S1),
    random_run(roll(1, 2, 1), S2).
test(equivalence_default, [true(S1 == S2)]) :-
    random_run(off, S1),
    random_run(default, S2).
% Without the general effect reset_all: every value stays in the values
% store (a trie) for the whole run.
test(equivalence_store, [true(S1 == S2)]) :-
    random_run(off, no_reset, S1),
    random_run(roll(1, 2, 1), no_reset, S2).
test(equivalence_store_default, [true(S1 == S2)]) :-
    random_run(off, no_reset, S1),
    random_run(default, no_reset, S2).
% A compiled effect condition (V = X) whose variable is bound to a fluent
% at run time is evaluated as holds/2 would: copy(favourite) sets copied to
% the value of favourite.
test(compiled_condition_fluent_argument, [true(V1-V2-V3 == r2-r2-7)]) :-
    set_roll_policy(off), initializeDB,
    eval(V1 = copied, [copy(favourite)], true),
    set_roll_policy(roll(0, 0, 0)), initializeDB,
    roll_db([copy(favourite)], H), eval(V2 = copied, H, true),
    roll_db([copy(7)], H2), eval(V3 = copied, H2, true).
test(compiled_effects_single) :-
    initializeDB, bat:single_effect(tick), bat:single_effect(move(_, _)),
    \+ bat:single_effect(reset_all).
test(forget_executed_after_roll) :-
    set_roll_policy(roll(0, 0, 0)), initializeDB, roll_db([move(r1, x), tick], H),
    forget_executed(tick), \+ eval(haveExecuted(tick), H, true),
    eval(haveExecuted(move(r1, x)), H, true).
% A non-ground fluent instance at the database: the most recently set one
% comes first, as regression over the whole history finds it.
test(nonground_newest_after_roll, [true(R1 == R2)]) :-
    H = [move(r2, lab), move(r1, hall)],
    set_roll_policy(off), initializeDB, once(bat:value(pos(R1), _, H)),
    set_roll_policy(roll(0, 0, 0)), initializeDB, roll_db(H, H1), once(bat:value(pos(R2), _, H1)).

:- end_tests(progression).

random_run(Policy, Snapshots) :-
    random_run(Policy, all, Snapshots).

random_run(Policy, Actions, Snapshots) :-
    set_roll_policy(Policy),
    initializeDB,
    set_random(seed(42)),
    numlist(1, 150, Steps),
    foldl(random_step(Actions), Steps, []-[], _-Rev),
    reverse(Rev, Snapshots).

random_step(Actions, _, H0-Acc, H-[Snap|Acc]) :-
    (   must_roll(H0) -> roll_db(H0, H1) ; H1 = H0 ),
    random_action(Actions, A),
    outcome(A, [A|H1], H),
    debug_snapshot(H, Snap0),
    findall(E, ( member(X, [tick, move(r1, x), heat, e(check_light, yes)]), eval(haveExecuted(X), H, true), E = X ), Ex),
    findall(M, eval(haveExecuted(M), H, true), Ms0),
    list_to_set(Ms0, Ms),             % every action, most recent first
    Snap = Snap0-Ex-Ms.

random_action(all, A) :-
    random_member(A, [tick, move(r1, hall), move(r2, kitchen), reset_all, pick(box), drop(box),
                      pick(ball), heat, blur(r1), sense_pos(r1), check_light, stop_interrupts,
                      copy(favourite)]).
random_action(no_reset, A) :-
    random_member(A, [tick, move(r1, hall), move(r2, kitchen), move(r1, lab), pick(box), drop(box),
                      pick(ball), heat, blur(r1), sense_pos(r1), check_light, stop_interrupts,
                      copy(favourite), copy(3)]).

outcome(sense_pos(R), H0, H) :- !, random_member(P, [hall, lab]), handle_sensing(sense_pos(R), H0, P, H).
outcome(check_light, H0, H) :- !, random_member(O, [yes, no]), handle_sensing(check_light, H0, O, H).
outcome(_, H, H).
