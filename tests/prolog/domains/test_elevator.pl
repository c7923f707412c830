:- use_module(library(plunit)).
:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').
:- use_module(cycle_sim).
:- ensure_loaded('../../../domains/elevator/elevator').

use_controller(N) :-
    retractall(user:controller(_)),
    (   N == default
    ->  true
    ;   assertz(user:controller(N))
    ).

online(N, Options, Actions, Result) :-
    use_controller(N),
    run_online(main, Options, Actions, Result).

offline(N, Actions) :-
    use_controller(N),
    initializeDB,
    once(do(main, [], H)),
    reverse(H, Actions).

% Buttons 1 and 4 are lit when looked at.
lights_1_4(look(N), V) :-
    ( memberchk(N, [1, 4]) -> V = on ; V = off ).

default_run([down, open, off(2), close, up, up, up, open, off(5), close,
             down, down, down, down, open]).

:- begin_tests(elevator_default, [cleanup(use_controller(default))]).

test(online, [true(A == Expected)]) :-
    default_run(Expected), online(default, [], A, final).
test(offline, [true(A == Expected)]) :-
    default_run(Expected), offline(default, A).
test(controller_1_is_default, [true(A == Expected)]) :-
    default_run(Expected), online(1, [], A, final).

:- end_tests(elevator_default).

:- begin_tests(elevator_search, [cleanup(use_controller(default))]).

test(least_motion, [true(A == [up, up, open, off(5), close, down, down, down, open,
                                off(2), close, down, open])]) :-
    online(2, [], A, final).
test(least_motion_offline, [true(A == [up, up, open, off(5), close, down, down, down, open,
                                        off(2), close, down, open])]) :-
    offline(2, A).
test(searchn_replans_on_call, [true(A == [down, open, exog(on(6)), off(2), close, up, up, up,
                                          open, off(5), close, up, open, off(6), close,
                                          down, down, down, down, down, open])]) :-
    online(5, [exog([3-on(6)])], A, final).
test(searchn_no_call, [true(A == Expected)]) :-
    default_run(Expected), online(5, [], A, final).

:- end_tests(elevator_search).

:- begin_tests(elevator_interrupts, [cleanup(use_controller(default))]).

test(nothing_happens, [true(A == [down, open, off(2), close, up, up, up, open, off(5), close,
                                  down, down, down, down, stop_interrupts])]) :-
    online(3, [], A, final).
test(call_and_heat, [true(A == [down, open, exog(on(4)), off(2), close, up, exog(heat), up,
                                exog(heat), open, exog(heat), toggle, off(4), close, up,
                                open, off(5), close, down, down, down, down,
                                stop_interrupts])]) :-
    online(3, [exog([2-on(4), 5-heat, 6-heat, 7-heat])], A, final).
test(cold_turns_fan_off, [true(A == [exog(heat), exog(heat), exog(heat), toggle,
                                     exog(cold), exog(cold), exog(cold), exog(cold),
                                     exog(cold), exog(cold), toggle, down])]) :-
    online(3, [exog([0-heat, 0-heat, 0-heat, 1-cold, 1-cold, 1-cold, 1-cold, 1-cold, 1-cold])],
           A0, final),
    length(A, 12), append(A, _, A0).
test(smoke_rings_until_reset, [true(A == [down, open, exog(smoke), ring, ring, exog(reset),
                                          reset_exec, down, open])]) :-
    online(3, [exog([2-smoke, 4-reset])], A0, final),
    length(A, 9), append(A, _, A0).
test(halt, [true(A == [down, exog(halt), halt_exec])]) :-
    online(3, [exog([1-halt])], A, final).

:- end_tests(elevator_interrupts).

:- begin_tests(elevator_sensing, [cleanup(use_controller(default))]).

test(look_and_serve, [true(A == [look(1), e(look(1), on), down, down, open, off(1), close,
                                 look(2), e(look(2), off), look(3), e(look(3), off),
                                 look(4), e(look(4), on), up, up, up, open, off(4), close,
                                 look(5), e(look(5), off), look(6), e(look(6), off),
                                 down, down, down, open])]) :-
    online(4, [sense(lights_1_4)], A, final).

:- end_tests(elevator_sensing).

:- begin_tests(elevator_rolling, [cleanup((set_roll_policy(default), use_controller(default)))]).

test(same_actions, [forall(member(N-Opts, [ default-[], 2-[], 5-[exog([3-on(6)])],
                                             3-[exog([2-on(4), 5-heat, 6-heat, 7-heat])],
                                             3-[exog([2-smoke, 4-reset])],
                                             4-[sense(lights_1_4)] ])),
                   true(Off == Default)]) :-
    set_roll_policy(off), online(N, [max(60)|Opts], Off, _),
    set_roll_policy(roll(2, 4, 1)), online(N, [max(60)|Opts], Kept, _),
    Kept == Off,
    set_roll_policy(default), online(N, [max(60)|Opts], Default, _).

:- end_tests(elevator_rolling).
