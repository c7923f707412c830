% A device manager written the 2024-25 way (the dev_gen.pl shape, our own
% code): started as `swipl modern_device.pl --host H --port P`, it reads
% `execute(N, Code)` terms and answers `sensing(Code, N, Outcome)`, written
% quoted and ended by a full stop and a space, no newline. It reports
% exog_action(on(3)) on connecting. The EM test drives it unchanged.
:- use_module(library(socket)).
:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    option_value(Argv, '--host', Host),
    option_value(Argv, '--port', PortAtom),
    atom_number(PortAtom, Port),
    tcp_connect(Host:Port, Stream, []),
    send(Stream, exog_action(on(3))),
    serve(Stream).

option_value([Key, Value|_], Key, Value) :- !.
option_value([_|Rest], Key, Value) :- option_value(Rest, Key, Value).

serve(Stream) :-
    read_term(Stream, Message, []),
    handle(Message, Stream).

handle(end_of_file, _) :- !, halt(1).
handle(terminate, Stream) :- !, close(Stream), halt(0).
handle(execute(N, Code), Stream) :- !,
    outcome(Code, Outcome),
    send(Stream, sensing(Code, N, Outcome)),
    serve(Stream).
handle(_, Stream) :- serve(Stream).

outcome(look(N), 1) :- integer(N), N > 2, !.
outcome(look(_), 0) :- !.
outcome(say(X), X) :- !.
outcome(_, ok).

send(Stream, Term) :-
    write_term(Stream, Term, [quoted(true)]),
    write(Stream, '. '),
    flush_output(Stream).
