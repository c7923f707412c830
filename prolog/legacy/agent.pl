:- module(legacy_agent,
          [ execute_action/5,         % +Action, +H, ?Type, -N, -Outcome
            init/0,
            fin/0
          ]).
/** <module> Legacy agents that are plain Prolog loops

Some legacy applications are no IndiGolog program: the 2015 Wumpus-FLUX
main file runs `main :- init, main_wumpus, fin`, a Prolog loop (the FLUX
agent) that executes each action itself by calling the old environment
manager's execute_action(Action, H, Type, N, Outcome) and waiting for
the outcome. In the daemon the C++ cycle runs programs step by step, so
such a goal runs as the program `legacy_prolog_agent(Goal)`:

  - its first step starts Goal in a Prolog thread of its own;
  - the thread's execute_action/5 posts the action to the cycle and waits;
    the step that receives it yields that action, which the cycle executes
    on its device (every action of the agent is a sensing action for the
    cycle: its outcome, `ok`, `1`, `0`, enters the history as e(A, O));
  - the next step reads the outcome from the history (`failed` when the
    device failed it) and hands it back to the thread, then waits for the
    thread's next action;
  - Goal's success makes the program final, its failure makes it fail,
    an exception is raised in the cycle (a runtime fault).

The program term records what was handed to the cycle
(`legacy_prolog_agent(Goal, step(N, A))`, the N-th action A): a step the
cycle abandons (an exogenous event interrupted it) leaves the program as
it was, and the step computed again finds the message it had taken
(received/2) and the outcome it had handed back (answered/1): nothing is
lost and nothing is sent twice. The wait for the thread takes messages
with signals blocked, 50 ms at a time, so that an interrupt never falls
between taking a message and recording it.

The thread is stopped when the daemon ends (at_halt/1) and when the run
ends the program. init/0 and fin/0, which started and stopped the old
environment manager, do nothing: the daemon's environment manager starts
the devices load_device/3 names.
*/

:- use_module(library(lists)).

:- dynamic agent/3, received/2, answered/1.

:- public agent_application/1, agent_action/1.

%!  agent_application(-Goal) is semidet.
%
%   The application is a Prolog agent: it loaded the FLUX interpreter,
%   defines main/0 and has no IndiGolog main program (proc(main, _),
%   mainControl/1). Goal is what the daemon runs.
agent_application(user:main) :-
    legacy_loader:component_loaded(flux),
    current_predicate(user:main/0),
    \+ predicate_property(user:main, imported_from(_)),
    \+ ( current_predicate(user:proc/2),
         ( user:proc(main, _) ; user:proc(mainControl(_), _) ) ).

%!  init is det.
%!  fin is det.
%
%   The old system's start and end of the environment manager: the
%   daemon does both around the run.
init.
fin.

                 /*******************************
                 *     THE PROGRAM CONSTRUCT    *
                 *******************************/

:- multifile transfinal:construct/1, transfinal:trans_c/4, transfinal:final_c/2.

transfinal:construct(legacy_prolog_agent(_)).
transfinal:construct(legacy_prolog_agent(_, _)).

transfinal:trans_c(E, H, legacy_prolog_agent(G, step(N, A)), [A|H]) :-
    E =.. [legacy_prolog_agent, G|_],
    next_message(E, H, N, Message),
    (   Message = action(A)
    ->  true
    ;   Message = error(Error)
    ->  stop_agent(G),
        throw(Error)
    ;   Message == done
    ->  fail
    ;   stop_agent(G),
        fail
    ).

transfinal:final_c(E, H) :-
    E =.. [legacy_prolog_agent, G|_],
    next_message(E, H, _, Message),
    Message == done,
    stop_agent(G).

%   next_message(+E, +H, -N, -Message): the agent's N-th message after
%   what E says was handed to the cycle (its outcome in H handed back).
next_message(legacy_prolog_agent(G), _, 1, Message) :-
    start_agent(G),
    message(G, 1, Message).
next_message(legacy_prolog_agent(G, step(N0, A)), H, N, Message) :-
    answer(G, N0, A, H),
    N is N0 + 1,
    message(G, N, Message).

start_agent(G) :-
    (   agent(G, _, _)
    ->  true
    ;   % Each outcome is read from the history (outcome_in_history/3):
        % the history must not be rolled forward under the agent's feet.
        projector:set_roll_policy(off),
        message_queue_create(Queue),
        sig_atomic(( thread_create(legacy_agent:run_agent(G, Queue), Thread, []),
                     assertz(agent(G, Thread, Queue)) )),
        print_message(informational,
                      format("legacy: running the Prolog agent ~q in thread ~w", [G, Thread]))
    ).

answer(G, N, A, H) :-
    (   answered(N)
    ->  true
    ;   outcome_in_history(A, H, Outcome),
        agent(G, Thread, _),
        sig_atomic(( thread_send_message(Thread, outcome(N, Outcome)),
                     assertz(answered(N)) ))
    ).

%   outcome_in_history(+A, +H, -Outcome): what the device answered to the
%   last A of H (exogenous events may have entered on top of it); when
%   A is no longer in H (the history was rolled forward all the same: an
%   application's roll policy), the last outcome of A the projector kept.
outcome_in_history(A, H, Outcome) :-
    (   member(Entry, H),
        (   Entry = e(A1, V), A1 == A
        ->  Outcome = V
        ;   Entry = failed(A1), A1 == A
        ->  Outcome = failed
        ;   Entry == A
        ->  Outcome = ok
        )
    ->  true
    ;   projector:sensed(A, S, [])
    ->  Outcome = S
    ;   Outcome = failed
    ).

message(G, N, Message) :-
    (   received(N, M)
    ->  Message = M
    ;   agent(G, _, Queue),
        repeat,
        sig_atomic(take_message(Queue, N)),
        !,
        received(N, Message)
    ).

take_message(Queue, N) :-
    thread_get_message(Queue, M, [timeout(0.05)]),
    assertz(received(N, M)).

%   Stops the agent's thread (when it still runs) and forgets it.
stop_agent(G) :-
    forall(retract(agent(G, Thread, Queue)),
           ( stop_thread(Thread),
             catch(message_queue_destroy(Queue), _, true) )).

stop_thread(Thread) :-
    (   catch(thread_property(Thread, status(running)), _, fail)
    ->  catch(thread_signal(Thread, throw(legacy_agent_stopped)), _, true)
    ;   true
    ),
    catch(thread_join(Thread, _), _, true).

stop_all :-
    forall(agent(G, _, _), stop_agent(G)).

:- at_halt(legacy_agent:stop_all).

                 /*******************************
                 *        IN THE THREAD         *
                 *******************************/

:- public run_agent/2.
run_agent(G, Queue) :-
    nb_setval(legacy_agent_queue, Queue),
    nb_setval(legacy_agent_actions, 0),
    (   catch(G, Error, true)
    ->  (   var(Error)
        ->  Result = done
        ;   Error == legacy_agent_stopped
        ->  Result = stopped
        ;   Result = error(Error)
        )
    ;   Result = failed
    ),
    (   Result == stopped
    ->  true
    ;   thread_send_message(Queue, Result)
    ).

%!  execute_action(+Action, +H, ?Type, -N, -Outcome) is det.
%
%   The old environment manager's execute_action/5, called by a Prolog
%   agent: the cycle executes Action on its device (routed by
%   how_to_execute/3); Outcome is the device's answer (`failed` when it
%   failed the action), N the number of the agent's action. H and Type
%   are not needed. Outside an agent's thread: an error.
execute_action(Action, _H, _Type, N, Outcome) :-
    (   catch(nb_getval(legacy_agent_queue, Queue), _, fail)
    ->  true
    ;   throw(error(context_error(execute_action/5, 'not in a legacy Prolog agent'), _))
    ),
    nb_getval(legacy_agent_actions, N0),
    N is N0 + 1,
    nb_setval(legacy_agent_actions, N),
    thread_send_message(Queue, action(Action)),
    thread_get_message(outcome(_, Outcome0)),
    Outcome = Outcome0.

%!  agent_action(+A) is semidet.
%
%   A is an action a Prolog agent asked the cycle for: system/flux.pl
%   makes it a sensing action (senses/2), so that the cycle records the
%   device's outcome in the history, where the next step reads it.
agent_action(A) :-
    nonvar(A),
    received(_, action(A1)),
    A1 =@= A,
    !.
