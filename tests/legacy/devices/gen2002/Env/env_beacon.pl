%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%
%  FILE: Env/env_beacon.pl  (written for indigologd's tests)
%
%  A device manager in the 2002-2015 style: the core comes from env_gen,
%  this file gives name_dev/1, initializeInterfaces/1,
%  finalizeInterfaces/1, execute/4 and handle_stream/1 for its own stream.
%
%  The building of the elevator domain, by a beacon that knows which call
%  buttons are lit: look(N) answers on for floors 2 and 5, off otherwise.
%  Executing look(3) also throws the exogenous event `heat`, reported
%  before the outcome. At start it runs a small child process whose output
%  (one term, `cold.`) is an exogenous event read from a stream of its own.
%  The outcome of look(6) waits for that event: when `cold` has not come by
%  then, execute/4 answers null (outcome not known yet) and the handler of
%  the feeder stream reports it after `cold` (so the run cannot end before
%  the main cycle has served the feeder).
%  Opening the door on floor 5 answers failed (execute/4 fails).
%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%
:- include(env_gen).                 % the core of the device manager
:- include('../lib/systemvar').      % global include of the old system

name_dev(beacon).

:- set_debug_level(1).

:- dynamic at_floor/1, beacon_args/1.
at_floor(3).

initializeInterfaces(L) :-
        assert(beacon_args(L)),
        report_message(system(1), ['Beacon arguments: ', L]),
        (member([mode, SMode], L) -> string_to_atom(SMode, Mode) ; Mode = plain),
        report_message(system(1), ['Beacon mode: ', Mode]),
        exec_group('sleep 0.5; echo "cold."', [null, feeder, null], P),
        assert(feeder_proc(P)),
        assert(listen_to(stream, feeder, feeder)).

finalizeInterfaces(_) :-
        report_message(system(1), 'Beacon closing'),
        (retract(feeder_proc(P)) -> proc_kill(P) ; true).

:- dynamic feeder_proc/1, got_cold/0, pending_look/2.

handle_stream(feeder) :-
        read(feeder, A),
        (A = end_of_file ->
             retract(listen_to(stream, feeder, feeder))
        ;
             report_exog_event(A, ['Exogenous action *', A, '* from the feeder']),
             assert(got_cold),
             (retract(pending_look(Action, N)) -> report_sensing(Action, N, off, _) ; true)
        ).

execute(look(6), sensing, N, S) :- \+ got_cold, !,
        assert(pending_look(look(6), N)),
        S = null.
execute(look(N), sensing, _, S) :- !,
        (N = 3 -> report_exog_event(heat, _) ; true),
        (member(N, [2, 5]) -> S = on ; S = off),
        report_message(action, ['look ', N, ' -> ', S]).
execute(up, _, _, ok) :- !,
        retract(at_floor(F)), F2 is F + 1, assert(at_floor(F2)).
execute(down, _, _, ok) :- !,
        retract(at_floor(F)), F2 is F - 1, assert(at_floor(F2)).
execute(open, _, _, ok) :- !,
        \+ at_floor(5).
execute(A, _, _, ok) :-
        report_message(action, ['Executing action: *', A, '*']).
