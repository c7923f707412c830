% devices/prolog/: the library legacy Prolog device managers call
% (device_lib.pl, loaded into user as run_manager.pl loads it) and the
% directives of theirs that run_manager.pl serves with our files.
:- load_files(user:'../../../devices/prolog/device_lib', [if(not_loaded)]).
:- load_files(user:'../../../devices/prolog/env_gen', [if(not_loaded)]).
:- use_module(library(plunit)).

:- dynamic user:indigologd_device_args/1.

with_args(Args, Goal) :-
    setup_call_cleanup(( retractall(user:indigologd_device_args(_)),
                         assertz(user:indigologd_device_args(Args)) ),
                       Goal,
                       retractall(user:indigologd_device_args(_))).

:- begin_tests(device_arguments).

test(legacy_pairs) :-
    with_args(['host=127.0.0.1', 'port=8001', 'idrun=\'indigolog(default)\'', 'ppits=10'],
              ( user:get_list_arguments(L),
                user:get_argument(port, P),
                user:get_argument(idrun, R) )),
    L == [[host, "127.0.0.1"], [port, "8001"], [idrun, "indigolog(default)"], [ppits, "10"]],
    P == "8001",
    R == "indigolog(default)".

test(modern_options) :-
    with_args(['--host', localhost, '--port', '9000', '--debug=3', '--verbose'],
              user:get_list_arguments(L)),
    L == [[host, "localhost"], [port, "9000"], [debug, "3"], [verbose, "true"]].

test(missing, [fail]) :-
    with_args(['host=h'], user:get_argument(port, _)).

:- end_tests(device_arguments).

:- begin_tests(device_library).

test(text) :-
    user:string_to_number("42", N), N == 42,
    user:string_to_term("robot(1, 1)", T), T == robot(1, 1),
    user:any_to_string(f(x), S), S == "f(x)",
    user:concat_atom([a, b, c], '-', A), A == 'a-b-c'.

test(change_action_state) :-
    user:change_action_state(a, 7, orderExecution, null, []),
    user:change_action_state(a, 7, finalExecution, ok, [e1]),
    user:change_action_state(a, 7, _, _, [e2]),
    user:actionState(7, State, Sensing, Exog),
    State-Sensing-Exog == finalExecution-ok-[e2, e1].

test(exec_group_pipe_and_stream_select) :-
    user:exec_group('echo "hello(world)."', [null, test_feed, null], Pid),
    user:stream_select([test_feed], 5, Ready),
    Ready \== [],
    read(test_feed, T),
    T == hello(world),
    read(test_feed, E),
    E == end_of_file,
    read(test_feed, E2),                                 % a handler that keeps reading
    E2 == end_of_file,
    user:stream_select([test_feed], 0, Ready2),          % past its end: left out
    Ready2 == [],
    user:proc_kill(Pid),
    close(test_feed).

test(sockets_frames_and_layout) :-
    tcp_socket(S), tcp_setopt(S, reuseaddr), tcp_bind(S, '127.0.0.1':Port), tcp_listen(S, 1),
    user:socket(internet, stream, test_em),
    user:connect(test_em, '127.0.0.1'/Port),
    tcp_accept(S, C, _), tcp_open_socket(C, Pair),
    stream_pair(Pair, In, Out),
    user:send_data_socket(test_em, [sensing, 1, on]),
    read_term(In, Got, []),
    Got == [unknown, [sensing, 1, on]],
    format(Out, "[unknown,[execute,2,sensing,look(2)]].~n", []), flush_output(Out),
    user:receive_data_socket(test_em, Frame),
    Frame == [unknown, [execute, 2, sensing, look(2)]],
    % the newline after the full stop is gone: the stream is not "ready"
    user:stream_select([test_em], 0, Ready),
    Ready == [],
    close(Pair),
    user:receive_data_socket(test_em, Eof),
    Eof == [unknown, [system, end_of_file]],
    user:close_socket(test_em),
    tcp_close_socket(S).

test(send_term_modern_framing) :-
    with_output_to(string(Text), user:send_term(current_output, exog_action('Hello World'))),
    Text == "exog_action('Hello World'). ".

test(dir_of_the_2024_config) :-
    user:dir(dev_simulator, F),
    sub_atom(F, _, _, 0, 'devices/dev_sim.pl').

:- end_tests(device_library).
