/*  device_lib.pl: the library calls legacy Prolog device managers make,
    loaded into `user` before the manager (by run_manager.pl).

    2002-2015 (lib/systemvar, lib/eclipse_swi of that system):
    report_message/2, set_debug_level/1, get_argument/2,
    get_list_arguments/1, string_to_number/2, string_to_term/2,
    any_to_string/2, concat_atom/2,3, join_atom/3, catch_fail/2,
    catch_succ/2, type_prolog/1, main_dir/1, get_integer/3, flush/1,
    the ECLiPSe-style sockets socket/3 + connect/2 with
    send_data_socket/2 and receive_data_socket/2, stream_select/3,
    call_to_exec/3, exec_group/3, proc_kill/1.

    2024-25 (config.pl, lib/common.pl, lib/utils.pl): logging/2,3,
    set_option/2, get_option/2, send_term/2, root_indigolog/1.

    Written for indigologd from the documented behaviour of those calls.
    Messages go to standard error (the daemon's log).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(socket)).
:- use_module(library(process)).
:- use_module(library(readutil)).

:- dynamic indigologd_debug_level/1, indigologd_socket/3, indigologd_option/2.
:- discontiguous indigologd_option/2.

indigologd_debug_level(1).

%%  Command line

%!  device_argument(?Key, ?Value) is nondet.
%
%   Value (a string) of `key=value`, `--key=value` or `--key value` on the
%   device's command line (after the manager file).
device_argument(Key, Value) :-
    indigologd_device_args(Args),
    argument_pairs(Args, Pairs),
    member(Key-Value, Pairs).

argument_pairs([], []).
argument_pairs([Arg|Rest], Pairs) :-
    atom_string(Arg, S),
    (   sub_string(S, 0, 2, _, "--")
    ->  sub_string(S, 2, _, 0, S1),
        (   key_value(S1, K, V)
        ->  Pairs = [K-V|More], Next = Rest
        ;   Rest = [V0|Rest1], \+ sub_atom(V0, 0, 2, _, '--')
        ->  atom_string(K, S1), atom_string(V0, V), Pairs = [K-V|More], Next = Rest1
        ;   atom_string(K, S1), Pairs = [K-"true"|More], Next = Rest
        )
    ;   key_value(S, K, V)
    ->  Pairs = [K-V|More], Next = Rest
    ;   Pairs = More, Next = Rest
    ),
    argument_pairs(Next, More).

key_value(S, K, V) :-
    sub_string(S, B, 1, A, "="), B > 0, !,
    sub_string(S, 0, B, _, K0), atom_string(K, K0),
    sub_string(S, _, A, 0, V0),
    unquoted_value(V0, V).

%   `idrun='indigolog(default)'` reaches us with its quotes when no shell
%   took them off.
unquoted_value(V0, V) :-
    string_length(V0, L), L >= 2,
    sub_string(V0, 0, 1, _, "'"), sub_string(V0, _, 1, 0, "'"), !,
    L2 is L - 2, sub_string(V0, 1, L2, _, V).
unquoted_value(V, V).

%!  get_argument(+Key, -Value) is semidet.
get_argument(Key, Value) :-
    device_argument(Key, Value),
    !.

%!  get_list_arguments(-Pairs) is det.
%
%   Every command line setting as [Key, Value] (Key an atom, Value a
%   string), in order, the form 2002-2015 managers get in initializeInterfaces/1.
get_list_arguments(Pairs) :-
    findall([K, V], device_argument(K, V), Pairs).

%%  Messages

set_debug_level(N) :-
    integer(N),
    retractall(indigologd_debug_level(_)),
    assertz(indigologd_debug_level(N)).

%!  report_message(+Type, +Message) is det.
%
%   Prints Message (text, a term, or a list of them) with its Type;
%   system(N) and debug(N) only when N is at most the debug level.
report_message(Type, Message) :-
    (   nonvar(Type), ( Type = system(N) ; Type = debug(N) ; Type = info(N) ), integer(N),
        indigologd_debug_level(Level), N > Level
    ->  true
    ;   message_text(Message, Text),
        device_label(Label),
        format(user_error, "~w [~w] ~w~n", [Label, Type, Text]),
        flush_output(user_error)
    ).

message_text(Message, Text) :-
    (   is_list(Message), Message \== []
    ->  maplist(part_text, Message, Parts), atomic_list_concat(Parts, Text)
    ;   part_text(Message, Text)
    ).

part_text(P, T) :-
    (   atomic(P) -> T = P ; format(atom(T), "~q", [P]) ).

device_label(Label) :-
    (   catch(user:name_dev(N), _, fail) -> true ; N = device ),
    format(atom(Label), "~w:", [N]).

%!  logging(+Type, +Format) is det.
%!  logging(+Type, +Format, +Args) is det.
%
%   2024-25 logging: info(N[, Module]) and debug(N[, Module]) only up to the
%   log level (set_option(log_level, N)).
logging(Type, Format) :- logging(Type, Format, []).
logging(Type, Format, Args) :-
    (   log_level_of(Type, N), get_option(log_level, Level), integer(Level), N > Level
    ->  true
    ;   catch(format(atom(Text), Format, Args), _, format(atom(Text), "~w ~q", [Format, Args])),
        device_label(Label),
        type_name(Type, Name),
        format(user_error, "~w ~w: ~w~n", [Label, Name, Text]),
        flush_output(user_error)
    ).

log_level_of(Type, N) :-
    compound(Type), arg(1, Type, N), integer(N),
    functor(Type, F, _), memberchk(F, [info, debug]).

type_name(Type, Name) :- ( compound(Type) -> functor(Type, Name, _) ; Name = Type ).

set_option(Option, Value) :-
    retractall(indigologd_option(Option, _)),
    assertz(indigologd_option(Option, Value)),
    (   Option == debug_level -> set_debug_level(Value) ; true ).
get_option(Option, Value) :- indigologd_option(Option, Value), !.

%%  Text and terms

concat_atom(List, Atom) :- atomic_list_concat(List, Atom).
concat_atom(List, Sep, Atom) :- atomic_list_concat(List, Sep, Atom).
join_atom(List, Sep, Atom) :- atomic_list_concat(List, Sep, Atom).

string_to_number(S, N) :-
    (   number(S) -> N = S ; atom_string(A, S), atom_number(A, N) ).
string_to_term(S, T) :-
    (   string(S) ; atom(S) ), !,
    term_string(T, S).
string_to_term(T, T).
any_to_string(T, S) :-
    (   string(T) -> S = T ; format(string(S), "~w", [T]) ).

get_integer(Low, N, High) :- between(Low, High, N).

catch_fail(Goal, Message) :-
    catch(Goal, Error, ( report_message(error, [Message, ': ', Error]), fail )).
catch_succ(Goal, Message) :-
    catch(Goal, Error, ( report_message(warning, [Message, ': ', Error]), true )),
    !.
catch_succ(_, Message) :-
    report_message(warning, [Message, ' (failed)']).

type_prolog(swi).

%!  main_dir(-Dir) is det.
%
%   The root of the legacy tree the manager lives in (the folder above
%   its Env/ or devices/ folder), with a trailing /.
main_dir(Dir) :-
    (   source_file(user:name_dev(_), File)
    ->  file_directory_name(File, D0), file_directory_name(D0, D1)
    ;   working_directory(D1, D1)
    ),
    (   sub_atom(D1, _, 1, 0, '/') -> Dir = D1 ; atom_concat(D1, '/', Dir) ).
root_indigolog(Dir) :- main_dir(Dir).

%!  dir(+Name, -File) is semidet.
%
%   The files of the 2024-25 tree config.pl named, under the root of the
%   tree the manager lives in: its device managers and exogenous-event
%   windows.
dir(Name, File) :-
    dir_file(Name, Rel),
    main_dir(Root),
    atom_concat(Root, Rel, File).

dir_file(dev_simulator, 'devices/dev_sim.pl').
dir_file(exog_tcltk_, 'devices/exog.tcl').
dir_file(exog_python_tcltk_, 'devices/exog_tk.py').

flush(S) :- flush_output(S).

%%  Sockets, ECLiPSe style: stream names are atoms

%!  socket(+Domain, +Type, +Name) is det.
%!  connect(+Name, +Address) is det.
%
%   Name becomes the alias of the connection's input; its output is
%   reached through send_data_socket/2 (and write_to_socket/2).
socket(internet, stream, Name) :-
    retractall(indigologd_socket(Name, _, _)),
    assertz(indigologd_socket(Name, unconnected, unconnected)).

connect(Name, Address) :-
    (   Address = Host/Port -> true ; Address = Host:Port ),
    tcp_connect(Host:Port, Pair, []),
    stream_pair(Pair, In, Out),
    set_stream(In, alias(Name)),
    retractall(indigologd_socket(Name, _, _)),
    assertz(indigologd_socket(Name, In, Out)).

socket_output(Name, Out) :-
    (   indigologd_socket(Name, _, Out0), Out0 \== unconnected
    ->  Out = Out0
    ;   Out = Name
    ).

%!  send_data_socket(+Name, +Data) is det.
%
%   Writes [Sender, Data] (Sender `unknown`, as the old library wrote it)
%   as a quoted term ended by `.` and a newline.
send_data_socket(Name, Data) :-
    socket_output(Name, Out),
    with_output_to(string(Text), write_term([unknown, Data], [quoted(true), ignore_ops(false)])),
    format(Out, "~s.~n", [Text]),
    flush_output(Out).

write_to_socket(Name, Text) :-
    socket_output(Name, Out),
    write(Out, Text),
    flush_output(Out).

%!  receive_data_socket(+Name, -Data) is det.
%
%   The next term on Name; [system, end_of_file] at end of file.
receive_data_socket(Name, Data) :-
    (   catch(read_term(Name, Term, []), Error,
              ( report_message(warning, ['Unreadable data on ', Name, ': ', Error]), Term = end_of_file ))
    ->  true
    ;   Term = end_of_file
    ),
    skip_buffered_layout(Name),
    (   Term == end_of_file
    ->  Data = [unknown, [system, end_of_file]]
    ;   Data = Term
    ).

%!  skip_buffered_layout(+Stream) is det.
%
%   Reads the layout (the newline, the space) that follows a term's full
%   stop and is already there. read_term/3 leaves it in the buffer, where
%   it would make the stream look ready to wait_for_input/3 for ever, so
%   that the device's other streams would never be served. Never blocks.
skip_buffered_layout(Stream) :-
    catch(skip_layout_(Stream), _, true).

skip_layout_(Stream) :-
    (   wait_for_input([Stream], [_], 0),
        peek_code(Stream, C),
        C \== -1,
        code_type(C, space)
    ->  get_code(Stream, _),
        skip_layout_(Stream)
    ;   true
    ).

close_socket(Name) :-
    (   retract(indigologd_socket(Name, In, Out))
    ->  catch(close(Out), _, true), catch(close(In), _, true)
    ;   catch(close(Name), _, true)
    ).

%!  stream_select(+Streams, +Timeout, -Ready) is det.
%
%   Ready are those of Streams with input; Timeout `block` waits for one.
%   Streams already past their end are left out (a closed pipe would
%   otherwise be ready for ever).
stream_select(Streams, Timeout, Ready) :-
    include(open_for_input, Streams, Open),
    (   Timeout == block -> T = infinite ; T = Timeout ),
    (   Open == []
    ->  ( T == infinite -> sleep(1) ; true ), Ready = []
    ;   wait_for_input(Open, Ready, T)
    ).

open_for_input(S) :-
    catch(( stream_property(S, input), \+ stream_property(S, end_of_stream(past)) ), _, fail).

%%  Processes

call_to_exec(_System, Command, Command).

%!  exec_group(+Command, +[In, Out, Err], -Pid) is det.
%
%   Runs Command with /bin/sh; a stream name in place of In, Out or Err
%   becomes a pipe with that alias, `null` is /dev/null.
exec_group(Command, [In, Out, Err], Pid) :-
    pipe_spec(In, InSpec, InPipe),
    pipe_spec(Out, OutSpec, OutPipe),
    pipe_spec(Err, ErrSpec, ErrPipe),
    process_create(path(sh), ['-c', Command],
                   [stdin(InSpec), stdout(OutSpec), stderr(ErrSpec), process(Pid)]),
    alias_pipe(In, InPipe), alias_pipe(Out, OutPipe), alias_pipe(Err, ErrPipe).
exec(Command, Streams, Pid) :- exec_group(Command, Streams, Pid).

pipe_spec(null, null, none) :- !.
pipe_spec(std, std, none) :- !.
pipe_spec(_, pipe(S), S).

alias_pipe(_, none) :- !.
alias_pipe(Name, S) :- set_stream(S, alias(Name)).

proc_kill(Pid) :- catch(process_kill(Pid), _, true).

%%  2024-25 terms on the EM stream

%!  send_term(+Stream, +Term) is det.
%
%   Term written quoted, ended by `. ` (the 2024-25 framing).
send_term(Stream, Term) :-
    with_output_to(string(Text), write_term(Term, [quoted(true)])),
    format(Stream, "~s. ", [Text]),
    flush_output(Stream).
