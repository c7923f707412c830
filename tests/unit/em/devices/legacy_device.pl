% A device manager written the 2002-2015 way (the manual's env_gen.pl
% shape, our own code): started as `swipl legacy_device.pl host=H port=P`,
% it connects to the EM, reads `[Sender, [execute, N, T, Code]]` terms with
% read_term/2 and answers `[Sender, [sensing, N, Outcome]]`, written as the
% old managers wrote them: write_term/3 with quoted(false), full stop,
% newline. The EM test drives it unchanged.
%
% Outcomes: look(N) gives `on` for odd N, `off` for even N; say(X) gives X
% back; anything else `ok`. On connecting it reports two exogenous events,
% the first of which no reader can parse (an unquoted atom with a space).
:- use_module(library(socket)).
:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    arg_value(Argv, host, Host),
    arg_value(Argv, port, PortAtom),
    atom_number(PortAtom, Port),
    tcp_connect(Host:Port, Stream, []),
    send(Stream, [legacy, [exog_action, 'Hello World']]),
    send(Stream, [legacy, [exog_action, on(7)]]),
    serve(Stream).

arg_value(Argv, Key, Value) :-
    member(Arg, Argv),
    atomic_list_concat([Key, Value], '=', Arg),
    !.

serve(Stream) :-
    read_term(Stream, Message, []),
    handle(Message, Stream).

handle(end_of_file, _) :- !, halt(1).
handle([_, [terminate]], Stream) :- !, close(Stream), halt(0).
handle([_, [execute, N, _Type, Code]], Stream) :- !,
    outcome(Code, Outcome),
    send(Stream, [legacy, [sensing, N, Outcome]]),
    serve(Stream).
handle(_, Stream) :- serve(Stream).

outcome(look(N), on) :- integer(N), N mod 2 =:= 1, !.
outcome(look(_), off) :- !.
outcome(say(X), X) :- !.
outcome(_, ok).

send(Stream, Term) :-
    write_term(Stream, Term, [quoted(false)]),
    write(Stream, '.'), nl(Stream),
    flush_output(Stream).
