/*  plunit tests for prolog/eval/know.pl: possible values narrowed by
    settles/rejects, causes with conditions, negation normal form, known
    against unknown, quantifiers over generators and lists, apply/2,
    caching, progression, and the dispatch through projector.pl.
*/
:- use_module(library(plunit)).
:- use_module('../../../prolog/eval/know').
:- use_module('../../../prolog/eval/projector', []).

% A small possible-values domain in user: a robot on squares 1..4 of a
% line, a treasure somewhere on 2..4, a door open or closed, a dial.
:- dynamic user:fun_fluent/1, user:initially/2, user:causes/4,
   user:settles/5, user:rejects/5, user:senses/1, user:proc/2,
   user:cache/1, user:prim_action/1.
:- discontiguous user:settles/5, user:rejects/5.

user:square(N) :- between(1, 4, N).
user:near(X, Y) :- Y is X + 1 ; Y is X - 1.
user:between_args(Lo, Hi, X) :- between(Lo, Hi, X).

user:fun_fluent(at).
user:fun_fluent(treasure).
user:fun_fluent(door).
user:fun_fluent(dial).
user:fun_fluent(seen(N)) :- user:square(N).

user:initially(at, 1).
user:initially(treasure, 2).
user:initially(treasure, 3).
user:initially(treasure, 4).
user:initially(door, open).
user:initially(door, closed).
user:initially(dial, 0).
user:initially(seen(N), false) :- user:square(N).

user:prim_action(right).
user:prim_action(flip).
user:prim_action(spin).
user:prim_action(look).
user:prim_action(peek).

% right moves one square unless at 4; through the door only when open.
user:causes(right, at, N, and(at < 4, N is at + 1)).
user:causes(right, seen(N), true, and(at < 4, N is at + 1)).
% flip: the door changes state (whatever it was).
user:causes(flip, door, closed, door = open).
user:causes(flip, door, open, door = closed).
% spin: the dial becomes 1 when the door is open; unknown door: 0 or 1.
user:causes(spin, dial, 1, door = open).

user:senses(look).
user:senses(peek).
% look: 1 when the treasure is here, 0 otherwise.
user:settles(look, 1, treasure, L, at = L).
user:rejects(look, 0, treasure, L, at = L).
% peek: the treasure is near (1) or not (0).
user:rejects(peek, 1, treasure, L, and(square(L), neg(near(at, L)))).
user:rejects(peek, 0, treasure, L, and(square(L), near(at, L))).
user:settles(peek, _, door, open, false).

% sniff: as peek, but the laws speak only of the value rejected (Y), as
% the legacy Wumpus domain's smell does: Y is bound before C is asked.
user:prim_action(sniff).
user:senses(sniff).
user:rejects(sniff, 1, treasure, Y, neg(near(at, Y))).
user:rejects(sniff, 0, treasure, Y, near(at, Y)).
% ping: two laws settle the dial; the first that applies wins.
user:prim_action(ping).
user:senses(ping).
user:settles(ping, 1, dial, 5, true).
user:settles(ping, 1, dial, 6, true).

user:proc(here(L), at = L).
user:proc(treasure_near, some(l, square, and(near(at, l), treasure = l))).

user:cache(_) :- fail.

reset :- know:initializeDB.

known(C, H) :- know:eval(C, H, true).
unknown(C, H) :- \+ know:eval(C, H, true), \+ know:eval(C, H, false).
pvals(F, H, Vs) :- findall(V, know:has_val(F, V, H), Vs).

:- begin_tests(know_initial, [setup(reset)]).

test(several_initial_values, [true(Vs == [2, 3, 4])]) :-
    pvals(treasure, [], Vs).
test(single_value_is_known) :-
    known(at = 1, []).
test(several_values_unknown) :-
    unknown(treasure = 2, []),
    unknown(door = open, []).
test(disjunction_of_all_values_known) :-
    known(or(door = open, door = closed), []).
test(false_is_known_false) :-
    know:eval(treasure = 1, [], false).
test(unknown_bool, [true(B == unknown)]) :-
    know:eval(door = open, [], B).
test(goal_over_all_values) :-
    known(treasure > 1, []),
    \+ known(treasure > 2, []).
% No initial value: no possible value (the legacy eval_know's reading).
test(no_initial_value, [fail]) :-
    know:has_val(seen(9), _, []).

:- end_tests(know_initial).

:- begin_tests(know_sensing, [setup(reset)]).

test(may_sense) :- know:may_sense.

test(settles_narrows_to_one, [true(Vs == [3])]) :-
    pvals(treasure, [e(look, 1), look, right, right], Vs).
test(rejects_removes, [true(Vs == [3, 4])]) :-
    pvals(treasure, [e(look, 0), look, right], Vs).
test(rejects_by_generator, [true(Vs == [2])]) :-
    % at 1, peek says near: only 2 is next to 1
    pvals(treasure, [e(peek, 1), peek], Vs).
test(rejects_near_zero, [true(Vs == [3, 4])]) :-
    pvals(treasure, [e(peek, 0), peek], Vs).
test(sensing_then_known) :-
    known(treasure = 3, [e(look, 1), look, right, right]).
test(rejecting_everything_is_ignored, [true(Vs == [2])]) :-
    % treasure known at 2, then look at 2 says 0: contradiction, ignored
    pvals(treasure, [e(look, 0), look, right, e(peek, 1), peek], Vs).
test(settles_with_false_condition, [true(Vs == [open, closed])]) :-
    pvals(door, [e(peek, 0), peek], Vs).
test(sensing_outcomes, [true(Os == [0, 1])]) :-
    know:sensing(look, Os).
test(not_sensing) :-
    \+ know:sensing(right, _).
test(handle_sensing, [true(H1 == [e(look, 1), look])]) :-
    know:handle_sensing(look, [look], 1, H1).
test(sensed, [true(S == 0)]) :-
    know:sensed(look, S, [e(look, 0), look, right]).
test(assume_settles, [true(Vs == [closed])]) :-
    know:assume(door, closed, [], H), pvals(door, H, Vs).

:- end_tests(know_sensing).

:- begin_tests(know_causes, [setup(reset)]).

test(deterministic_effect, [true(Vs == [2])]) :-
    pvals(at, [right], Vs).
test(condition_false_keeps_value, [true(Vs == [4])]) :-
    pvals(at, [right, right, right, right, right], Vs).
test(effect_on_parametric_fluent) :-
    known(seen(2) = true, [right]),
    known(seen(3) = false, [right]).
test(effect_of_unknown_value, [true(Vs == [closed, open])]) :-
    pvals(door, [flip], Vs0), msort(Vs0, Vs).
test(flip_known_door) :-
    know:assume(door, open, [], H),
    known(door = closed, [flip|H]).
test(conditional_effect_keeps_old_where_it_may_not_apply, [true(Vs == [0, 1])]) :-
    pvals(dial, [spin], Vs0), msort(Vs0, Vs).
test(conditional_effect_known_condition, [true(Vs == [1])]) :-
    know:assume(door, open, [], H), pvals(dial, [spin|H], Vs).
test(conditional_effect_known_false, [true(Vs == [0])]) :-
    know:assume(door, closed, [], H), pvals(dial, [spin|H], Vs).

:- end_tests(know_causes).

:- begin_tests(know_nnf).

nnf(C, N) :- know:nnf(C, N).

test(neg_and, [true(N == or(neg(a), neg(b)))]) :- nnf(neg(and(a, b)), N).
test(neg_or, [true(N == and(neg(a), neg(b)))]) :- nnf(neg(or(a, b)), N).
test(double_neg, [true(N == a)]) :- nnf(neg(neg(a)), N).
test(neg_some, [true(N == all(x, d, neg(p(x))))]) :- nnf(neg(some(x, d, p(x))), N).
test(neg_all, [true(N == some(x, d, neg(p(x))))]) :- nnf(neg(all((x, d), p(x))), N).
test(neg_impl, [true(N == and(a, neg(b)))]) :- nnf(neg(impl(a, b)), N).
test(impl, [true(N == or(neg(a), b))]) :- nnf(impl(a, b), N).
test(equiv, [true(N == and(or(neg(a), b), or(neg(b), a)))]) :- nnf(equiv(a, b), N).
test(neg_true, [true(N == false)]) :- nnf(neg(true), N).
test(prolog_connectives, [true(N == or(neg(a), b))]) :- nnf(\+ (a, \+ b), N).
test(var_list, [true(N == all(x, d, all(y, e, neg(p(x, y)))))]) :-
    nnf(neg(some([(x, d), (y, e)], p(x, y))), N).
test(no_domain, [true(N == some(x, '$none', p(x)))]) :- nnf(some(x, p(x)), N).
test(proc_expanded, [true(N == neg(at = 3)), setup(reset)]) :- nnf(neg(here(3)), N).
test(unbound, [error(instantiation_error)]) :- nnf(neg(_), _).

:- end_tests(know_nnf).

:- begin_tests(know_conditions, [setup(reset)]).

test(neg_known_when_no_value_possible) :-
    known(neg(treasure = 1), []).
test(neg_unknown) :-
    \+ known(neg(treasure = 2), []).
test(some_generator_known) :-
    % the treasure is somewhere in 2..4: known, though where is not
    known(some(l, square, treasure = l), []).
test(some_list_unknown) :-
    \+ known(some(l, [2, 3], treasure = l), []).
test(all_generator) :-
    known(all(l, [5, 6], neg(treasure = l)), []),
    \+ known(all(l, square, neg(treasure = l)), []).
test(neg_some_is_all_neg) :-
    known(neg(some(l, [1, 5], treasure = l)), []),
    \+ known(neg(some(l, [1, 2], treasure = l)), []).
test(binding_known_instances, [true(Ls == [1])]) :-
    findall(L, known(at = L, []), Ls).
test(binding_only_known, [true(Ls == [])]) :-
    findall(L, known(treasure = L, []), Ls).
test(proc_abbreviation) :-
    known(here(1), []),
    known(neg(here(2)), []).
test(abbreviation_with_quantifier) :-
    \+ known(treasure_near, []),
    known(treasure_near, [e(peek, 1), peek]).
test(apply) :-
    known(apply(between_args(1, 4), [at]), []),
    \+ known(apply(between_args(3, 4), [treasure]), []),
    known(apply(between_args(2, 4), [treasure]), []).
test(know_and_kwhether) :-
    known(kwhether(at), []),
    \+ known(kwhether(treasure), []),
    known(kwhether(treasure), [e(look, 1), look, right]),
    known(neg(know(treasure = 2)), []),
    known(know(treasure = 2), [e(look, 1), look, right]).
test(findall_known, [true(L == [1, 2])]) :-
    % peek at 1 says not near (2 out), look at 2 says not here
    known(findall_known(x, and(square(x), neg(treasure = x)), L),
          [e(look, 0), look, right, e(peek, 0), peek]).
test(findall_known_none, [true(L == [1])]) :-
    known(findall_known(x, and(square(x), neg(treasure = x)), L), []).
test(nested_fluent) :-
    known(seen(at) = false, []),
    known(seen(at) = true, [right]).
test(have_executed) :-
    known(haveExecuted(right), [look, right]),
    \+ known(haveExecuted(flip), [look, right]).
test(interrupts_running) :-
    known(interrupts_running, [right]),
    \+ known(interrupts_running, [stop_interrupts]).
test(calc_arg_known, [true(A == go(1))]) :-
    know:calc_arg(go(at), A, []).
test(calc_arg_unknown) :-
    \+ know:calc_arg(go(treasure), _, []).

:- end_tests(know_conditions).

:- begin_tests(know_progression, [setup(reset)]).

test(roll_keeps_meaning) :-
    H = [e(look, 0), look, right],
    pvals(treasure, H, Before),
    know:roll_db(H, H1),
    H1 == [],
    pvals(treasure, [], After),
    Before == After,
    known(at = 2, []),
    known(haveExecuted(right), []),
    know:sensed(look, 0, []).
test(roll_parametric, [setup(reset)]) :-
    know:roll_db([right, right], []),
    known(seen(2) = true, []),
    known(seen(3) = true, []),
    known(seen(4) = false, []).
test(roll_flat, [setup(reset)]) :-
    % a long run rolled step by step: the db never holds more than one
    % entry per fluent
    forall(between(1, 200, _), know:roll_db([flip], _)),
    aggregate_all(count, know:db_pv(_, door, _), 1),
    pvals(door, [], Vs), msort(Vs, [closed, open]).
test(policy, [setup(reset), cleanup(know:set_roll_policy(default))]) :-
    know:set_roll_policy(roll(2, 5, 1)),
    \+ know:must_roll([a, b, c]),
    know:can_roll([a, b, c]),
    know:must_roll([a, b, c, d, e, f]),
    know:roll_db([right, right], H1),
    H1 == [right],
    known(at = 3, H1).
test(policy_off, [setup(reset), cleanup(know:set_roll_policy(default))]) :-
    know:set_roll_policy(off),
    \+ know:must_roll([a, b]),
    know:roll_db([right], [right]).
test(snapshot, [setup(reset), true(P == [at-1, dial-0, door-one_of([open, closed])])]) :-
    know:debug_snapshot([], Pairs),
    include([F-_]>>memberchk(F, [at, door, dial]), Pairs, P).

:- end_tests(know_progression).

:- begin_tests(know_cache, [setup(reset)]).

test(cached_same_values, [cleanup(retractall(user:cache(at)))]) :-
    assertz(user:cache(at)),
    know:initializeDB,
    H = [right, right],
    pvals(at, H, [3]),
    pvals(at, H, [3]),
    variant_sha1(at-H, Key),
    know:cached_pv(Key, [3]).
test(long_history_without_rolling_is_linear, [true(Vs-Ds == [4]-[closed, open])]) :-
    % every level's conditions ask for at and door one level below:
    % without the memo this is exponential in the length
    know:initializeDB,
    length(H0, 150), maplist(=(right), H0),
    length(H1, 150), maplist(=(flip), H1),
    append(H0, H1, H),
    call_with_time_limit(20, ( pvals(at, H, Vs), pvals(door, [spin|H], Ds0), msort(Ds0, Ds) )).

:- end_tests(know_cache).

:- begin_tests(know_dispatch).

test(projector_dispatches_to_know, [cleanup(projector:set_projector(bat))]) :-
    projector:set_projector(know),
    projector:current_projector(know),
    projector:initializeDB,
    projector:eval(treasure > 1, [], true),
    \+ projector:eval(treasure = 2, [], true).

:- end_tests(know_dispatch).

:- begin_tests(know_value_bound, [setup(reset)]).

% at 2: a sniff (1) keeps the squares next to 2 (3 of 2, 3, 4).
test(rejects_value_bound, [true(Vs == [3])]) :-
    pvals(treasure, [e(sniff, 1), sniff, right], Vs).
% at 1: no sniff (0) rejects 2, the square next to 1.
test(rejects_value_bound_negative, [true(Vs == [3, 4])]) :-
    pvals(treasure, [e(sniff, 0), sniff], Vs).
test(rejects_then_known) :-
    known(treasure = 4, [e(sniff, 0), sniff, right, e(sniff, 0), sniff]).
test(rejects_progressed, [true(Vs == [3])]) :-
    reset,
    know:roll_db([e(sniff, 1), sniff, right], []),
    pvals(treasure, [], Vs),
    reset.
test(settles_first_law, [true(Vs == [5])]) :-
    pvals(dial, [e(ping, 1), ping], Vs).

:- end_tests(know_value_bound).
