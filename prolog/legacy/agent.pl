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
it was. Both sides keep what they say to each other in facts, the
agent's N-th message (posted/2) and the outcome of its N-th action
(outcome/2), and only wake the other up through its message queue: the
step computed again finds the message, and finds the outcome handed back
already; an interrupt, which may fall anywhere in the step, loses nothing
and sends nothing twice. (Taking a message with signals blocked,
sig_atomic/1, would do the same if SWI-Prolog 9.0.4 delivered a signal
raised meanwhile; it does not, reliably.)

The thread is stopped when the daemon ends (at_halt/1) and when the run
ends the program. init/0 and fin/0, which started and stopped the old
environment manager, do nothing: the daemon's environment manager starts
the devices load_device/3 names.
*/

:- use_module(library(lists)).

:- dynamic agent/3, posted/2, outcome/2.

% A Prolog agent's state is its thread's stack: the journal cannot save
% it in a snapshot (prolog/daemon/run_snapshot.pl), and keeps the whole run.
:- multifile run_snapshot:refuses/1.
run_snapshot:refuses('a Prolog agent (legacy_prolog_agent) keeps its state in its own thread') :-
    agent(_, _, _).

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

% Indexed on the construct: every other program's steps never see these.
transfinal:trans_c(legacy_prolog_agent(G), H, E1, H1) :-
    legacy_agent:agent_trans(legacy_prolog_agent(G), H, E1, H1).
transfinal:trans_c(legacy_prolog_agent(G, S), H, E1, H1) :-
    legacy_agent:agent_trans(legacy_prolog_agent(G, S), H, E1, H1).
transfinal:final_c(legacy_prolog_agent(G), H) :-
    legacy_agent:agent_final(legacy_prolog_agent(G), H).
transfinal:final_c(legacy_prolog_agent(G, S), H) :-
    legacy_agent:agent_final(legacy_prolog_agent(G, S), H).

:- public agent_trans/4, agent_final/2.

agent_trans(E, H, legacy_prolog_agent(G, step(N, A)), [A|H]) :-
    arg(1, E, G),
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

agent_final(E, H) :-
    arg(1, E, G),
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

%   The agent's record comes first, its thread (by alias) second: a step
%   interrupted in between starts the thread when computed again, and
%   never a second one.
start_agent(G) :-
    (   agent(G, Thread, _)
    ->  (   catch(thread_property(Thread, status(_)), error(_, _), fail)
        ->  true
        ;   create_agent_thread(G)
        )
    ;   retractall(posted(_, _)),
        retractall(outcome(_, _)),
        % Each outcome is read from the history (outcome_in_history/3):
        % the history must not be rolled forward under the agent's feet.
        projector:set_roll_policy(off),
        flag(legacy_agent_threads, K, K + 1),
        format(atom(Thread), "legacy_agent_~w", [K]),
        message_queue_create(Queue),
        assertz(agent(G, Thread, Queue)),
        create_agent_thread(G)
    ).

create_agent_thread(G) :-
    agent(G, Thread, Queue),
    thread_create(legacy_agent:run_agent(G, Queue), _, [alias(Thread)]),
    print_message(informational,
                  format("legacy: running the Prolog agent ~q in thread ~w", [G, Thread])).

%   The outcome of the agent's N-th message (action A): a fact first, then
%   a wake-up. Computed again, the step wakes the agent again (harmless).
answer(G, N, A, H) :-
    (   outcome(N, _)
    ->  true
    ;   outcome_in_history(A, H, Outcome),
        assertz(outcome(N, Outcome))
    ),
    (   agent(G, Thread, _)
    ->  catch(thread_send_message(Thread, wake), error(_, _), true)
    ;   true                            % its last message was read and it ended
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

%   The agent's messages are facts (posted/2) it asserts before it wakes
%   the cycle through the queue: an interrupt that ends the wait (or
%   takes a wake-up with it) loses nothing.
%   The facts outlive the agent: a final step computed again, after it
%   stopped the agent, reads the same last message.
message(G, N, Message) :-
    repeat,
    (   posted(N, M)
    ->  !,
        Message = M
    ;   agent(G, _, Queue)
    ->  thread_get_message(Queue, _, [timeout(0.2)]),
        fail
    ;   !,
        fail
    ).

%   Stops the agent's thread (when it still runs) and then forgets it:
%   an interrupt anywhere in between leaves the record, and the step
%   computed again stops what is left. Only errors are caught, so that
%   an interrupt raised meanwhile ends the step.
stop_agent(G) :-
    forall(agent(G, Thread, Queue),
           ( stop_thread(Thread),
             catch(message_queue_destroy(Queue), error(_, _), true) )),
    retractall(agent(G, _, _)).

stop_thread(Thread) :-
    (   catch(thread_property(Thread, status(running)), error(_, _), fail)
    ->  catch(thread_signal(Thread, throw(legacy_agent_stopped)), error(_, _), true)
    ;   true
    ),
    catch(thread_join(Thread, _), error(_, _), true).

stop_all :-
    forall(agent(G, _, _), stop_agent(G)).

:- at_halt(legacy_agent:stop_all).

                 /*******************************
                 *        IN THE THREAD         *
                 *******************************/

:- public run_agent/2.
run_agent(G, Queue) :-
    nb_setval(legacy_agent_queue, Queue),
    nb_setval(legacy_agent_messages, 0),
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
    ;   post(Result, _)
    ).

post(Message, N) :-
    nb_getval(legacy_agent_queue, Queue),
    nb_getval(legacy_agent_messages, N0),
    N is N0 + 1,
    nb_setval(legacy_agent_messages, N),
    assertz(posted(N, Message)),
    thread_send_message(Queue, wake).

%!  execute_action(+Action, +H, ?Type, -N, -Outcome) is det.
%
%   The old environment manager's execute_action/5, called by a Prolog
%   agent: the cycle executes Action on its device (routed by
%   how_to_execute/3); Outcome is the device's answer (`failed` when it
%   failed the action), N the number of the agent's action. H and Type
%   are not needed. Outside an agent's thread: an error.
execute_action(Action, _H, _Type, N, Outcome) :-
    (   catch(nb_getval(legacy_agent_queue, _), _, fail)
    ->  true
    ;   throw(error(context_error(execute_action/5, 'not in a legacy Prolog agent'), _))
    ),
    post(action(Action), N),
    thread_self(Me),
    repeat,
    (   outcome(N, Outcome0)
    ->  !,
        Outcome = Outcome0
    ;   thread_get_message(Me, wake, [timeout(0.2)]),
        fail
    ).

%!  agent_action(+A) is semidet.
%
%   A is an action a Prolog agent asked the cycle for: system/flux.pl
%   makes it a sensing action (senses/2), so that the cycle records the
%   device's outcome in the history, where the next step reads it.
agent_action(A) :-
    nonvar(A),
    posted(_, action(A1)),
    A1 =@= A,
    !.
