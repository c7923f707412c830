% Prolog agents (prolog/legacy/agent.pl): a FLUX main file written for
% ECLiPSe (our fixture tests/legacy/gen2002/Examples/FluxDigger) loads,
% its main/0 becomes the program legacy_prolog_agent(user:main), and
% trans/final, called as the cycle calls them, hand its actions out and
% the outcomes back. A step computed again (after an interrupt) loses
% nothing and sends nothing twice.
:- use_module('../../../prolog/indigologd').
:- use_module(library(plunit)).
:- use_module(library(time)).

fixture('tests/legacy/gen2002/Examples/FluxDigger/main_ecl.pl').

load_fixture :-
    fixture(File),
    indigologd:load_application([File], Errors),
    assertion(Errors == []).

:- load_fixture.

                 /*******************************
                 *   THE FIXTURE'S WORLD        *
                 *******************************/

% digger.world: 4x4, Wumpus (3,3), pit (4,1), gold (3,4); the robot at
% (1,1) facing east.
:- dynamic robot/3, carried/0.

reset_world :-
    retractall(robot(_, _, _)),
    retractall(carried),
    assertz(robot(1, 1, east)).

world_pit(4, 1).
world_wumpus(3, 3).
world_gold(3, 4).

outcome(enter, ok).
outcome(climb, ok).
outcome(turn, 1) :-
    retract(robot(X, Y, D)),
    turned(D, D1),
    assertz(robot(X, Y, D1)).
outcome(moveFwd, 1) :-
    retract(robot(X, Y, D)),
    step(D, X, Y, X1, Y1),
    assertz(robot(X1, Y1, D)).
outcome(pickGold, 1) :-
    assertz(carried).
outcome(senseBreeze, B) :-
    robot(X, Y, _),
    ( world_pit(PX, PY), 1 =:= abs(PX - X) + abs(PY - Y) -> B = 1 ; B = 0 ).
outcome(smell, S) :-
    robot(X, Y, _),
    ( world_wumpus(WX, WY), 1 =:= abs(WX - X) + abs(WY - Y) -> S = 1 ; S = 0 ).
outcome(senseGold, G) :-
    robot(X, Y, _),
    ( world_gold(X, Y), \+ carried -> G = 1 ; G = 0 ).

turned(east, south). turned(south, west). turned(west, north). turned(north, east).
step(east, X, Y, X1, Y) :- X1 is X + 1.
step(west, X, Y, X1, Y) :- X1 is X - 1.
step(north, X, Y, X, Y1) :- Y1 is Y + 1.
step(south, X, Y, X, Y1) :- Y1 is Y - 1.

%   run(+P, +H, -Actions, -End): the cycle's loop, the device answering
%   from the world above.
run(P, H, Actions, End) :-
    (   transfinal:final(P, H)
    ->  Actions = [], End = final
    ;   transfinal:trans(P, H, P1, [A|H])
    ->  once(outcome(A, O)),
        Actions = [A|As],
        run(P1, [e(A, O), A|H], As, End)
    ;   Actions = [], End = failed
    ).

%   run_until(+Last, +P, +H, -P1, -H1): the cycle's loop until the device
%   answered the action Last; P1 and H1 are the program and history then.
run_until(Last, P, H, P1, H1) :-
    transfinal:trans(P, H, P2, [A|H]),
    once(outcome(A, O)),
    H2 = [e(A, O), A|H],
    (   A == Last
    ->  P1 = P2, H1 = H2
    ;   run_until(Last, P2, H2, P1, H1)
    ).

%   final_again(-Again, -Joined): whether the final step computed again is
%   final, after a first one that stopped the agent (Again), and after one
%   cut short once the agent's thread had ended (Joined).
final_again(Again, Joined) :-
    fresh_run,
    run_until(climb, legacy_prolog_agent(user:main), [], P, H),
    (   transfinal:final(P, H), transfinal:final(P, H),
        \+ legacy_agent:agent(_, _, _)
    ->  Again = true
    ;   Again = false
    ),
    fresh_run,
    run_until(climb, legacy_prolog_agent(user:main), [], P2, H2),
    legacy_agent:agent(_, Thread, Queue),
    H2 = [e(climb, _)|_],
    legacy_agent:answer(user:main, 40, climb, H2),  % the outcome handed back
    thread_join(Thread, _),
    message_queue_destroy(Queue),
    (   transfinal:final(P2, H2),
        \+ legacy_agent:agent(_, _, _)
    ->  Joined = true
    ;   Joined = false
    ).

expected([enter, senseBreeze, smell, senseGold, turn, turn, turn, moveFwd,
          senseBreeze, smell, senseGold, moveFwd, senseBreeze, smell, senseGold,
          moveFwd, senseBreeze, smell, senseGold, turn, moveFwd, senseBreeze,
          smell, senseGold, moveFwd, senseBreeze, smell, senseGold, pickGold,
          turn, turn, moveFwd, moveFwd, turn, turn, turn, moveFwd, moveFwd,
          moveFwd, climb]).

quietly(Goal) :-
    with_output_to(string(_), Goal).

fresh_run :-
    legacy_agent:stop_all,
    retractall(legacy_agent:posted(_, _)),
    retractall(legacy_agent:outcome(_, _)),
    reset_world.

%   Raises an exception into Target every 7 ms until told to stop.
interrupter(Target) :-
    thread_self(Me),
    repeat,
    (   thread_get_message(Me, stop, [timeout(0.007)])
    ->  !
    ;   catch(thread_signal(Target, legacy_agent_test:interrupt_step), _, true),
        fail
    ).

% Run by the target thread: an exception while it computes a step only.
legacy_agent_test:interrupt_step :-
    (   nb_current(in_step, true)
    ->  nb_setval(in_step, false),      % one per step: none after it
        throw(step_interrupt)
    ;   true
    ).

run_interrupted(P, H, Actions, End, C0, C) :-
    catch(( nb_setval(in_step, true),
            ( step(P, H, R) -> true ; R = failed ),
            nb_setval(in_step, false) ),
          step_interrupt,
          R = interrupted),
    (   R == interrupted
    ->  C1 is C0 + 1,
        run_interrupted(P, H, Actions, End, C1, C)
    ;   R == final
    ->  Actions = [], End = final, C = C0
    ;   R = trans(P1, A)
    ->  once(outcome(A, O)),
        Actions = [A|As],
        run_interrupted(P1, [e(A, O), A|H], As, End, C0, C)
    ;   Actions = [], End = R, C = C0
    ).

step(P, H, R) :-
    (   transfinal:final(P, H)
    ->  R = final
    ;   transfinal:trans(P, H, P1, [A|H])
    ->  R = trans(P1, A)
    ;   R = failed
    ).

:- begin_tests(legacy_agent, [setup(fresh_run), cleanup(fresh_run)]).

test(program) :-
    indigologd:main_program('', '', P),
    assertion(P == legacy_prolog_agent(user:main)).

test(loader_maps_flux) :-
    legacy_loader:legacy_component('../../Interpreters/flux/flux', C1),
    legacy_loader:legacy_component('/x/Interpreters/flux/fluent.chr', C2),
    assertion(C1-C2 == flux-flux),
    assertion(legacy_loader:component_loaded(flux)).

% ECLiPSe's set_flag directives of the main file left SWI-Prolog's own
% set_flag/2 (a flag counter the daemon's modules use) alone.
test(set_flag_is_swi) :-
    set_flag(legacy_agent_test_flag, 7),
    get_flag(legacy_agent_test_flag, V),
    assertion(V == 7).

test(runs_to_the_end) :-
    fresh_run,
    quietly(run(legacy_prolog_agent(user:main), [], Actions, End)),
    expected(Expected),
    assertion(Actions == Expected),
    assertion(End == final),
    assertion(\+ legacy_agent:agent(_, _, _)).

% The same step computed twice (the cycle abandoned the first) gives the
% same action, and the outcome is handed back once.
test(step_again) :-
    fresh_run,
    P0 = legacy_prolog_agent(user:main),
    quietly(( transfinal:trans(P0, [], P1, H1),
              transfinal:trans(P0, [], P1b, H1b) )),
    assertion(P1-H1 == P1b-H1b),
    assertion(H1 == [enter]),
    H2 = [e(enter, ok)|H1],
    quietly(( \+ transfinal:final(P1, H2),
              transfinal:trans(P1, H2, P2, H3),
              transfinal:trans(P1, H2, P2b, H3b) )),
    assertion(P2-H3 == P2b-H3b),
    assertion(H3 = [senseBreeze|_]),
    aggregate_all(count, legacy_agent:outcome(1, _), Sent),
    assertion(Sent == 1).

% The final step computed again (the cycle abandoned the first after it
% had stopped the agent) is final again; so is one whose first try was
% cut short after the agent's thread ended but before it was forgotten.
test(final_again) :-
    quietly(final_again(Again, Joined)),   % the agent's thread writes too
    assertion(Again == true),
    assertion(Joined == true).

% An exception raised into the step while it waits for the agent (as the
% cycle's interrupt does): the step computed again gets the action.
test(interrupted_wait) :-
    fresh_run,
    setenv('DIGGER_THINK', '0.3'),
    P0 = legacy_prolog_agent(user:main),
    catch(quietly(call_with_time_limit(0.05, transfinal:trans(P0, [], _, _))),
          time_limit_exceeded, Interrupted = true),
    unsetenv('DIGGER_THINK'),
    assertion(Interrupted == true),
    quietly(transfinal:trans(P0, [], _, H1)),
    assertion(H1 == [enter]).

% Interrupts raised into the steps every few milliseconds, as the cycle's
% step interrupt does (an exception at any point of the step, which is
% then computed again): the same run.
test(interrupted_often) :-
    fresh_run,
    setenv('DIGGER_THINK', '0.02'),
    thread_self(Me),
    thread_create(interrupter(Me), Interrupter, []),
    call_cleanup(quietly(run_interrupted(legacy_prolog_agent(user:main), [], Actions, End, 0, Count)),
                 ( thread_send_message(Interrupter, stop),
                   thread_join(Interrupter, _),
                   unsetenv('DIGGER_THINK') )),
    expected(Expected),
    assertion(Actions == Expected),
    assertion(End == final),
    assertion(Count > 10).

% Exogenous events on top of the outcome; a failed action.
test(outcome_under_events) :-
    legacy_agent:outcome_in_history(smell, [ping, e(smell, 1), smell, e(smell, 0), smell], O1),
    assertion(O1 == 1),
    legacy_agent:outcome_in_history(turn, [abort, failed(turn), turn], O2),
    assertion(O2 == failed),
    legacy_agent:outcome_in_history(climb, [ping, climb], O3),
    assertion(O3 == ok).

% The run ends while the agent waits for an outcome: its thread stops.
test(stopped) :-
    fresh_run,
    quietly(transfinal:trans(legacy_prolog_agent(user:main), [], _, _)),
    legacy_agent:agent(_, Thread, _),
    legacy_agent:stop_all,
    assertion(\+ legacy_agent:agent(_, _, _)),
    assertion(\+ catch(thread_property(Thread, status(_)), _, fail)).

% Every action the agent asked for is a sensing action for the cycle.
test(sensing) :-
    fresh_run,
    quietly(transfinal:trans(legacy_prolog_agent(user:main), [], _, _)),
    assertion(projector:sensing(enter, _)),
    assertion(\+ projector:sensing(jump, _)).

% The agent's goal raises an exception: the step raises it (the cycle's
% runtime fault); it fails: no step and not final (the program failed).
test(agent_error, [throws(boom)]) :-
    fresh_run,
    quietly(transfinal:trans(legacy_prolog_agent(user:agent_boom), [], _, _)).

test(agent_fails) :-
    fresh_run,
    P = legacy_prolog_agent(user:agent_gives_up),
    quietly(( \+ transfinal:final(P, []),
              \+ transfinal:trans(P, [], _, _) )),
    assertion(\+ legacy_agent:agent(_, _, _)).

:- end_tests(legacy_agent).

user:agent_boom :- throw(boom).
user:agent_gives_up :- fail.
