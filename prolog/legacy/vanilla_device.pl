/*  The vanilla device: runs the execute/2 and exog_occurs/1 of an
    application written for the vanilla interpreter, as a device manager
    of the 2002-2015 kind. Started by the daemon (legacy_vanilla) as

        swipl vanilla_device.pl host=H port=P app=FILE

    it loads indigologd's Prolog and FILE into user, connects to the
    environment manager at H:P, and answers each [_, [execute, N, T, A]]
    with [vanilla, [sensing, N, Sr]] where execute(A, Sr) (`ok` when Sr is
    left unbound; `failed` when execute/2 fails or raises). The exogenous
    actions exog_occurs(A) gives (one per call, for as long as it
    succeeds) are reported after every action, before its outcome (so they
    enter the history before the next step, as in the vanilla cycle), and
    every half second while no action is asked for. ask_execute/2 and
    ask_exog_occurs/1, which vanilla files delegate to, read standard
    input as the vanilla interpreter did.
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
    user:consult(File),
    forall(member(PI, [ask_execute/2, ask_exog_occurs/1]),
           offer(PI)).

%   The vanilla interpreter's own execute/2 and exog_occurs/1, which files
%   delegate to, unless the file defines them.
offer(PI) :-
    (   current_predicate(user:PI)
    ->  true
    ;   user:import(vanilla_device:PI)
    ).

%!  ask_execute(+A, -Sr) is det.
%
%   Prints A; for a sensing action reads its outcome, a term, from
%   standard input (`failed` at its end). Non-sensing actions give 0.
:- public ask_execute/2, ask_exog_occurs/1.
ask_execute(A, Sr) :-
    format("Executing action: ~q~n", [A]),
    (   catch(user:senses(A, _), _, fail)
    ->  format("~q: ", [A]),
        flush_output,
        read(Sr0),
        (   Sr0 == end_of_file -> Sr = failed ; Sr = Sr0 )
    ;   Sr = 0
    ).

%!  ask_exog_occurs(-A) is semidet.
%
%   A is an exogenous action typed on standard input; fails when none
%   (`nil`, or no input).
ask_exog_occurs(A) :-
    wait_for_input([user_input], [_], 0),
    read(A0),
    A0 \== end_of_file,
    A0 \== nil,
    A = A0.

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

%   The vanilla cycle asked exog_occurs(A) before every step, adding A
%   to the history for as long as it succeeded.
report_exogenous(Stream) :-
    report_exogenous(Stream, 1000).

report_exogenous(Stream, Left) :-
    (   Left > 0,
        catch(user:exog_occurs(A), Error, (print_message(error, Error), fail)),
        A \== nil
    ->  send(Stream, [vanilla, [exog_action, A]]),
        Left1 is Left - 1,
        report_exogenous(Stream, Left1)
    ;   true
    ).

send(Stream, Term) :-
    write_term(Stream, Term, [quoted(true)]),
    write(Stream, '.'),
    nl(Stream),
    flush_output(Stream).
