/*  The vanilla device: runs the execute/2 and exog_occurs/1 of an
    application written for the vanilla interpreter, as a device manager
    of the 2002-2015 kind. Started by the daemon (legacy_vanilla) as

        swipl vanilla_device.pl host=H port=P app=FILE

    it loads indigologd's Prolog and FILE into user, connects to the
    environment manager at H:P, and answers each [_, [execute, N, T, A]]
    with [vanilla, [sensing, N, Sr]] where execute(A, Sr) (`ok` when Sr is
    left unbound; `failed` when execute/2 fails or raises).

    Exogenous actions are asked as the vanilla cycle asked them: once
    before the first step (before connecting; sent as soon as connected)
    and once before every step that follows an
    action (after execute/2, before its outcome is sent, so that they
    enter the history before the next step), calling exog_occurs(A) again
    for as long as A is an exogenous action of the application
    (exog_action/1); the first answer that is none (a failure, `nil`,
    `true`, end of file, any other term) ends the asking. Nothing is asked
    while no action is: exog_occurs/1 may block on the terminal, as it did.

    ask_execute/2 and ask_exog_occurs/1, which vanilla files delegate to,
    talk to the terminal as the vanilla interpreters did: each action is
    written on a line; a sensing action's outcome is read (`end_of_file`
    at the end of the input, as read/1 gives it); an exogenous action is
    read after the prompt (`help` lists them).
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
    % Asked before connecting: they are the first thing the daemon hears
    % from the device, right when it connects, before its first step.
    exogenous_actions(First),
    tcp_connect(Host:Port, Stream, []),
    forall(member(A, First), send_exog(Stream, A)),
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
offer(Name/Arity) :-
    (   current_predicate(user:Name/Arity)
    ->  true
    ;   functor(Head, Name, Arity),
        assertz((user:Head :- vanilla_device:Head))
    ).

%!  ask_execute(+A, -Sr) is det.
%
%   Writes A; for a sensing action reads its outcome, a term, from
%   standard input (`end_of_file` at its end). Non-sensing actions leave
%   Sr unbound.
:- public ask_execute/2, ask_exog_occurs/1.
ask_execute(A, Sr) :-
    (   catch(user:senses(A, _), _, fail)
    ->  format("~w:", [A]),
        flush_output,
        read(Sr)
    ;   format("~w~n", [A]),
        flush_output
    ).

%!  ask_exog_occurs(-A) is det.
%
%   A is the term typed on standard input after the prompt (`nil` or
%   `true` for none, `end_of_file` at the end of the input); `help` lists
%   the exogenous actions and asks again.
ask_exog_occurs(A) :-
    format("Exogenous input:"),
    flush_output,
    read(A0),
    (   A0 == help
    ->  findall(E, catch(user:exog_action(E), _, fail), Es),
        format("Available exogenous actions: ~w~n", [Es]),
        ask_exog_occurs(A)
    ;   A = A0
    ).

:- dynamic here/1.
:- prolog_load_context(directory, Dir), assertz(here(Dir)).

daemon_prolog(File) :-
    here(Dir),
    file_directory_name(Dir, Prolog),
    directory_file_path(Prolog, 'indigologd.pl', File).

serve(Stream) :-
    read_term(Stream, Message, []),
    handle(Message, Stream).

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

%   The vanilla cycle asked exog_occurs(A) before every step, adding A to
%   the history and asking again for as long as A was an exogenous action.
report_exogenous(Stream) :-
    exogenous_actions(As),
    forall(member(A, As), send_exog(Stream, A)).

exogenous_actions(As) :-
    exogenous_actions(1000, As).

exogenous_actions(Left, As) :-
    (   Left > 0,
        catch(once(user:exog_occurs(A)), Error, (print_message(error, Error), fail)),
        application_exog(A)
    ->  As = [A|As1],
        Left1 is Left - 1,
        exogenous_actions(Left1, As1)
    ;   As = []
    ).

send_exog(Stream, A) :-
    send(Stream, [vanilla, [exog_action, A]]).

%   An exogenous action the application declares (the daemon's own system
%   requests were no exogenous actions of the vanilla interpreter).
application_exog(A) :-
    callable(A),
    catch(user:exog_action(A), _, fail),
    \+ only_system_exog(A),
    !.

only_system_exog(A) :-
    catch(legacy_entry:system_exog_action(A), _, fail),
    \+ ( catch(clause(user:exog_action(A), Body), _, fail),
          Body \= legacy_entry:system_exog_action(_),
          catch(user:Body, _, fail) ).

send(Stream, Term) :-
    write_term(Stream, Term, [quoted(true)]),
    write(Stream, '.'),
    nl(Stream),
    flush_output(Stream).
