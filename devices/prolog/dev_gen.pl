/*  dev_gen.pl: indigologd's implementation of the 2024-25 device manager
    core (what `:- include(dev_gen)` gives a manager file).

    The manager defines name_dev/1, initialize_interfaces/0,
    finalize_interfaces/0, execute/3 (Action, N, Outcome) and, for its own
    streams (added with add_stream_to_pool/2), handle_stream/1. This file
    gives it:

      start/0             connect to the EM (--host H --port P, or
                          host=H port=P; --debug N), initialize_interfaces,
                          the stream pool loop, finalize_interfaces,
                          halt_device/0
      handle_data/2       what the EM sent: execute(N, Action) runs
                          execute/3 and reports its outcome; terminate or
                          end of file ends the loop
      report_exog/1       exog_action(A) to the EM
      report_sensing/3    sensing(A, N, Outcome) to the EM
      halt_device/0, break_device/0, order_device_termination/0

    The EM stream's ends are aliased em_read_stream and em_write_stream;
    frames are the 2024-25 ones: terms ended by `. ` (docs/devices.md). An
    EM that writes the 2002-2015 frames ([Sender, [execute, N, T, A]], as
    indigologd does for a device given with --device) is answered in
    those frames.
*/

:- use_module(library(streampool)).

:- dynamic terminate/0, listen_to/3, env_manager/2, dev_gen_framing/1.
:- dynamic handle_stream/1, handle_data/2.
:- discontiguous handle_stream/1, handle_data/2, execute/3.

wait_until_close(0).

start :-
    (   catch(dev_gen_run, Error,
              ( logging(error, "Device manager stopped by an exception: ~q", [Error]), fail ))
    ->  true
    ;   logging(error, "For some reason the device manager has stopped"),
        halt(1)
    ).

dev_gen_run :-
    name_dev(Name),
    logging(info(1, gen), "Initializing device manager ~w", [Name]),
    (   get_argument(host, SHost), get_argument(port, SPort)
    ->  atom_string(Host, SHost), string_to_number(SPort, Port)
    ;   logging(error, "No --host H --port P (or host=H port=P) on the command line"),
        halt(2)
    ),
    (   get_argument(debug, SDebug), catch(string_to_number(SDebug, Debug), _, fail)
    ->  set_option(log_level, Debug)
    ;   true
    ),
    catch(tcp_connect(Host:Port, Pair, []), Error,
          ( logging(error, "Cannot connect to the EM at ~w:~w: ~q", [Host, Port, Error]), halt(1) )),
    assertz(env_manager(Host:Port, Pair)),
    stream_pair(Pair, In, Out),
    set_stream(In, alias(em_read_stream)),
    set_stream(Out, alias(em_write_stream)),
    add_stream_to_pool(In, handle_stream(env_manager)),
    logging(info(1, gen), "Initializing required interfaces..."),
    initialize_interfaces,
    !,
    logging(info(1, gen), "Starting device manager main cycle..."),
    stream_pool_main_loop,
    logging(info(1, gen), "Finalizing domain interfaces..."),
    catch_succ(finalize_interfaces, 'finalize_interfaces/0'),
    catch(close(Pair), _, true),
    halt_device.

halt_device :-
    (   wait_until_close(Seconds) -> true ; Seconds = 0 ),
    sleep(Seconds),
    halt.

break_device :-
    logging(info(1, gen), "Device manager breaking.."),
    break.

order_device_termination :-
    (   terminate -> true ; assertz(terminate) ),
    close_stream_pool.

handle_stream(env_manager) :-
    (   catch(read_term(em_read_stream, Data, []), Error,
              ( logging(warning, "Unreadable data from the EM: ~q", [Error]), Data = end_of_file ))
    ->  true
    ;   Data = end_of_file
    ),
    skip_buffered_layout(em_read_stream),   % the space after the full stop
    logging(info(3, gen), "Received data from EM: ~q", [Data]),
    (   Data == end_of_file
    ->  delete_stream_from_pool(em_read_stream)
    ;   true
    ),
    handle_data(env_manager, Data).

handle_data(env_manager, [_Sender, Data]) :-
    is_list(Data),
    !,
    retractall(dev_gen_framing(_)),
    assertz(dev_gen_framing(legacy)),
    (   Data = [execute, N, _Type, Action]
    ->  handle_data(env_manager, execute(N, Action))
    ;   Data = [terminate]
    ->  handle_data(env_manager, terminate)
    ;   handle_data(env_manager, Data)
    ).
handle_data(env_manager, Data) :-
    memberchk(Data, [terminate, finish, end_of_file]),
    !,
    logging(info(2, gen), "Termination requested by the EM: ~w", [Data]),
    order_device_termination.
handle_data(env_manager, execute(N, Action)) :-
    !,
    logging(info(3, gen), "About to execute action ~w: ~q", [N, Action]),
    (   catch(execute(Action, N, SR), Error,
              ( logging(error, "execute/3 of ~q: ~q", [Action, Error]), fail ))
    ->  logging(action, "Action ~w executed with outcome: ~q", [N, [Action, SR]])
    ;   logging(action, "Action ~w FAILED to execute (assumed failed)", [[Action, N]]),
        SR = failed
    ),
    report_sensing(Action, N, SR).
handle_data(env_manager, Data) :-
    logging(warning, "No rule for handling data: ~q", [Data]).

report_exog(A) :-
    logging(exogaction, "Exogenous action occurred: ~q", [A]),
    (   dev_gen_framing(legacy)
    ->  send_data_socket(em_write_stream, [exog_action, A])
    ;   send_term(em_write_stream, exog_action(A))
    ).

report_sensing(A, N, SR) :-
    logging(sensing, "Sending sensing of action ~w to EM: ~q", [N, [A, SR]]),
    (   dev_gen_framing(legacy)
    ->  send_data_socket(em_write_stream, [sensing, N, SR])
    ;   send_term(em_write_stream, sensing(A, N, SR))
    ).
