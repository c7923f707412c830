/*  The vanilla device: runs the execute/2 and exog_occurs/1 of an
    application written for the vanilla interpreter, as a device manager
    of the 2002-2015 kind. Started by the daemon (legacy_vanilla) as

        swipl vanilla_device.pl host=H port=P app=FILE

    it loads indigologd's Prolog and FILE into user, connects to the
    environment manager at H:P, and answers each [_, [execute, N, T, A]]
    with [vanilla, [sensing, N, Sr]] where execute(A, Sr) (`ok` when Sr is
    left unbound; `failed` when execute/2 fails or raises). The exogenous
    actions exog_occurs/1 gives are reported after every action, before its
    outcome (so they enter the history before the next step, as in the
    vanilla cycle), and every half second while no action is asked for.
*/
:- module(vanilla_device, []).
:- use_module(library(socket)).
:- use_module(library(lists)).
:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    argument(Argv, host, Host),
    argument(Argv, port, PortText),
    argument(Argv, app, File),
    atom_number(PortText, Port),
    load_application(File),
    tcp_connect(Host:Port, Stream, []),
    report_exogenous(Stream),
    serve(Stream).

argument(Argv, Key, Value) :-
    (   member(Arg, Argv),
        atom_concat(Key, '=', Prefix),
        atom_concat(Prefix, Value, Arg)
    ->  true
    ;   format(user_error, "vanilla device: no ~w= argument~n", [Key]),
        halt(2)
    ).

load_application(File) :-
    daemon_prolog(Daemon),
    use_module(Daemon, []),
    user:consult(File).

:- dynamic here/1.
:- prolog_load_context(directory, Dir), assertz(here(Dir)).

daemon_prolog(File) :-
    here(Dir),
    file_directory_name(Dir, Prolog),
    directory_file_path(Prolog, 'indigologd.pl', File).

serve(Stream) :-
    (   wait_for_input([Stream], [_], 0.5)
    ->  read_term(Stream, Message, []),
        handle(Message, Stream)
    ;   report_exogenous(Stream),
        serve(Stream)
    ).

handle(end_of_file, _) :- !, halt(1).
handle([_, [terminate]], Stream) :- !, close(Stream), halt(0).
handle([_, [execute, N, _Type, Action]], Stream) :- !,
    outcome(Action, Outcome),
    report_exogenous(Stream),
    send(Stream, [vanilla, [sensing, N, Outcome]]),
    serve(Stream).
handle(_, Stream) :-
    serve(Stream).

outcome(Action, Outcome) :-
    catch(user:execute(Action, Sr), Error,
          ( print_message(error, Error), Sr = failed )),
    !,
    (   var(Sr) -> Outcome = ok ; Outcome = Sr ).
outcome(_, failed).

report_exogenous(Stream) :-
    (   catch(user:exog_occurs(Actions), Error, (print_message(error, Error), fail)),
        is_list(Actions)
    ->  forall(member(A, Actions), send(Stream, [vanilla, [exog_action, A]]))
    ;   true
    ).

send(Stream, Term) :-
    write_term(Stream, Term, [quoted(true)]),
    write(Stream, '.'),
    nl(Stream),
    flush_output(Stream).
