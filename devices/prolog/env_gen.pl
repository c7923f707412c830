/*  env_gen.pl: indigologd's implementation of the 2002-2015 device
    manager core (what `:- include(env_gen)` gives a manager file).

    The manager defines name_dev/1, initializeInterfaces/1,
    finalizeInterfaces/1, execute/4 (Action, Type, N, Outcome) and, for
    its own streams, handle_stream/1 and listen_to/3 facts. This file
    gives it:

      start/0                 connect to the EM (host=H port=P, or
                              --host/--port), initializeInterfaces(Args),
                              main_cycle/0, finalize, halt_device/0
      main_cycle/0            wait on every listen_to/3 stream, call
                              handle_stream/1 on each ready one, until
                              order_device_termination/0
      report_exog_event(A, M) exogenous event A to the EM (M printed)
      report_sensing(A, N, S, M)  outcome S of action number N to the EM
      change_action_state(A, N, State, Sensing, LExog)  action records
      halt_device/0, order_device_termination/0, break_device/0,
      close_all_sockets/0, finalize/1

    Frames on the EM socket are the 2002-2015 ones: [Sender, Data] terms
    ended by `.` and a newline (docs/devices.md).
*/

:- dynamic terminate/0, listen_to/3, env_manager/2, actionState/4.
:- dynamic handle_stream/1.
:- discontiguous handle_stream/1, execute/4.

%   How long the device holds before halting (the old managers held so
%   that a person could read their terminal; none is open here).
wait_until_close(0).

start :-
    (   catch(env_gen_run, Error,
              ( report_message(error, ['Device manager stopped by an exception: ', Error]), fail ))
    ->  true
    ;   report_message(error, 'For some reason the device manager has stopped'),
        halt(1)
    ).

env_gen_run :-
    name_dev(Name),
    report_message(system(1), ['Initializing device manager ', Name]),
    (   get_argument(host, SHost), get_argument(port, SPort)
    ->  atom_string(Host, SHost), string_to_number(SPort, Port)
    ;   report_message(error, 'No host=H port=P (or --host H --port P) on the command line'),
        halt(2)
    ),
    assertz(env_manager(Host, Port)),
    (   get_argument(debug, SDebug), catch(string_to_number(SDebug, Debug), _, fail)
    ->  set_debug_level(Debug)
    ;   true
    ),
    socket(internet, stream, env_manager),
    catch(connect(env_manager, Host/Port), Error,
          ( report_message(error, ['Cannot connect to the environment manager at ', Host, ':', Port,
                                   ': ', Error]),
            halt(1) )),
    assertz(listen_to(socket, env_manager, env_manager)),
    get_list_arguments(Args),
    report_message(system(1), 'Initializing required interfaces...'),
    initializeInterfaces(Args),
    report_message(system(1), 'Starting main cycle'),
    !,
    main_cycle,
    report_message(system(1), 'Finalizing domain interfaces...'),
    !,
    finalize(Args),
    halt_device.

halt_device :-
    (   wait_until_close(Seconds) -> true ; Seconds = 0 ),
    sleep(Seconds),
    halt.

break_device :-
    report_message(system(1), 'Device manager breaking..'),
    break.

finalize(Args) :-
    report_message(system(3), 'Closing the device...'),
    catch_succ(finalizeInterfaces(Args), 'finalizeInterfaces/1'),
    close_all_sockets.

close_all_sockets :-
    forall(retract(listen_to(socket, _, Name)), catch_succ(close_socket(Name), 'close')).

main_cycle :-
    repeat,
    findall(S, listen_to(stream, _, S), Streams),
    findall(S, listen_to(socket, _, S), Sockets),
    append(Streams, Sockets, All),
    report_message(system(3), ['Waiting for data on ', All]),
    (   All == []
    ->  order_device_termination
    ;   stream_select(All, block, Ready),
        ready_names(All, Ready, Names),
        report_message(system(3), ['Streams ready: ', Names]),
        handle_streams(Names)
    ),
    terminate,
    !.

%   The names of listen_to/3 (what handle_stream/1 is called with) whose
%   streams are ready.
ready_names(All, Ready, Names) :-
    include(is_ready(Ready), All, Names).

is_ready(Ready, Name) :-
    member(R, Ready),
    same_stream(R, Name),
    !.

same_stream(A, B) :- A == B, !.
same_stream(A, B) :-
    catch(( stream_handle(A, SA), stream_handle(B, SB), SA == SB ), _, fail).

stream_handle(S, H) :-
    (   atom(S) -> stream_property(H, alias(S)) ; H = S ).

handle_streams([]).
handle_streams([S|Ss]) :-
    (   catch(handle_stream(S), Error,
              ( report_message(error, ['Handling data on ', S, ': ', Error]), fail ))
    ->  true
    ;   report_message(warning, ['No handling of the data on ', S])
    ),
    handle_streams(Ss).

order_device_termination :-
    (   terminate -> true ; assertz(terminate) ).

handle_stream(env_manager) :-
    receive_data_socket(env_manager, Frame),
    (   Frame = [_, Data] -> true ; Data = Frame ),
    env_manager_data(Data).

env_manager_data(Data) :-
    (   Data == [terminate] ; Data == [system, end_of_file] ),
    !,
    report_message(system(2), ['Termination requested: ', Data]),
    (   Data == [system, end_of_file]
    ->  retractall(listen_to(socket, env_manager, env_manager))
    ;   true
    ),
    order_device_termination.
env_manager_data([execute, N, Type, Action]) :-
    !,
    change_action_state(Action, N, orderExecution, null, []),
    report_message(system(3), ['About to execute ', Action, ' (', N, ')']),
    (   catch(execute(Action, Type, N, S), Error,
              ( report_message(error, ['execute/4 of ', Action, ': ', Error]), fail ))
    ->  true
    ;   report_message(error, ['Action ', Action, ' could not be executed (failed)']),
        S = failed
    ),
    (   S \== null -> report_sensing(Action, N, S, _) ; true ).
env_manager_data(Data) :-
    report_message(warning, ['Unknown message from the environment manager: ', Data]).

report_exog_event(A, Message) :-
    (   var(Message)
    ->  report_message(exogaction, ['Exogenous action ', A, ' occurred'])
    ;   report_message(exogaction, Message)
    ),
    send_data_socket(env_manager, [exog_action, A]).

report_sensing(A, N, S, Message) :-
    (   var(Message)
    ->  report_message(sensing, ['Sending sensing to manager: ', (A, N, S)])
    ;   report_message(sensing, Message)
    ),
    send_data_socket(env_manager, [sensing, N, S]).

%!  change_action_state(+A, +N, ?State, ?Sensing, ?LExog) is det.
%
%   actionState(N, State, Sensing, ExogEvents) of action number N:
%   `orderExecution` starts the record; later calls change what is bound
%   (LExog is added to the events).
change_action_state(_, N, State, _, _) :-
    State == orderExecution,
    !,
    retractall(actionState(N, _, _, _)),
    assertz(actionState(N, orderExecution, null, [])).
change_action_state(_, N, State, Sensing, LExog) :-
    (   retract(actionState(N, State0, Sensing0, Exog0)) -> true
    ;   State0 = unknown, Sensing0 = null, Exog0 = []
    ),
    ( var(State) -> State1 = State0 ; State1 = State ),
    ( var(Sensing) -> Sensing1 = Sensing0 ; Sensing1 = Sensing ),
    ( var(LExog) -> Exog1 = Exog0 ; append(LExog, Exog0, Exog1) ),
    assertz(actionState(N, State1, Sensing1, Exog1)).
