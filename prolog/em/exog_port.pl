:- module(exog_port,
          [ exog_line/3,              % +Line, -Kind, -Text
            exog_line/4,              % +Line, -Kind, -Text, +Options
            system_request/1          % ?Name
          ]).
/** <module> One line of the exogenous-event port, read as data

The exogenous port (docs/exog-port.md) hands every line it receives to
exog_line/3. The line is read with SWI-Prolog's own reader as *data*: the
term is never called, it may not hold variables, and its nesting and length
are bounded before and after reading, because the reader and writeq/1
recurse on the C stack and a hostile line must cost an error reply, not the
thread. The decision is returned as plain text so the C++ side never has to
look inside a term.
*/

:- use_module(library(error)).

%!  system_request(?Name) is nondet.
%
%   Name is a request to the daemon rather than an exogenous action of the
%   domain, obeyed whatever the program: `halt` and `abort` end or fail the
%   run (entering the history as the system exogenous actions of the same
%   name, which the system interrupts of prioritized_interrupts/1 act on;
%   the cycle itself ends any other program), `debug` writes a snapshot,
%   `pause`, `resume` and `status` go to the cycle directly.
system_request(halt).
system_request(abort).
system_request(pause).
system_request(resume).
system_request(debug).
system_request(status).

%!  exog_line(+Line, -Kind, -Text) is det.
%!  exog_line(+Line, -Kind, -Text, +Options) is det.
%
%   Decide what one port line (string, without its newline) is. Kind is
%   `system` (Text is the request name), `action` (Text is the exogenous
%   action in canonical writeq/1 form, checked against user:exog_action/1)
%   or `error` (Text is a one-line reason for the reply). Never fails and
%   never throws for any content of Line.  Options:
%
%     - max_length(+Chars)  longest line read (default 65536)
%     - max_depth(+Depth)   deepest nesting of brackets and of the term
%       read; list tails do not count, so long lists are fine (default 256)
exog_line(Line, Kind, Text) :-
    exog_line(Line, Kind, Text, []).

exog_line(Line, Kind, Text, Options) :-
    must_be(list, Options),
    (   memberchk(max_length(MaxLength), Options) -> true ; MaxLength = 65536 ),
    (   memberchk(max_depth(MaxDepth), Options) -> true ; MaxDepth = 256 ),
    (   catch(decide(Line, MaxLength, MaxDepth, Decision0),
              Error,
              error_decision(Error, Decision0))
    ->  Decision = Decision0
    ;   Decision = error(format("unreadable line", []))
    ),
    decision_reply(Decision, Kind, Text).

decide(Line, MaxLength, MaxDepth, Decision) :-
    string_length(Line, Length),
    (   Length > MaxLength
    ->  Decision = error(format("line too long (~D > ~D characters)", [Length, MaxLength]))
    ;   split_string(Line, "", " \t\r\n", [""])
    ->  Decision = error(format("empty line", []))
    ;   Length > MaxDepth,      % shorter lines cannot nest deeper
        string_codes(Line, Codes),
        bracket_depth(Codes, 0, 0, Brackets),
        Brackets > MaxDepth
    ->  Decision = error(format("term nested too deep (more than ~d)", [MaxDepth]))
    ;   read_line_term(Line, Term, Decision0)
    ->  (   nonvar(Decision0)
        ->  Decision = Decision0
        ;   classify(Term, MaxDepth, Decision)
        )
    ).

%   read_line_term(+Line, -Term, -Decision)
%
%   Read exactly one term from Line (the final `.` is optional);
%   Decision stays unbound when the read succeeded. Trailing text other
%   than layout or a `%` comment is refused: `a. b.` is two terms, not one.
read_line_term(Line, Term, Decision) :-
    read_term_from_atom(Line, Term,
                        [ syntax_errors(error),
                          variable_names(Bindings),
                          quasi_quotations(QuasiQuotations),
                          subterm_positions(Position),
                          cycles(false),
                          module(user)
                        ]),
    (   QuasiQuotations \== []
    ->  Decision = error(format("quasi quotations are not accepted", []))
    ;   Bindings \== []
    ->  findall(Name, member(Name=_, Bindings), Names),
        atomic_list_concat(Names, ',', NameList),
        Decision = error(format("variables are not accepted: ~w", [NameList]))
    ;   \+ only_layout_after(Line, Position)
    ->  Decision = error(format("one term per line: text after the term", []))
    ;   true
    ).

%   only_layout_after(+Line, +Position)
%
%   After the term (its subterm position ends at arg 2 of every position
%   form) come at most a full stop, layout and a line comment.
only_layout_after(Line, Position) :-
    arg(2, Position, End),
    sub_string(Line, End, _, 0, Rest0),
    (   ( Rest0 == "" ; Rest0 == "." )      % the usual lines, decided at once
    ->  true
    ;   layout_after(Rest0)
    ).

layout_after(Rest0) :-
    split_string(Rest0, "", " \t\r\n", [Rest1]),
    (   string_concat(".", Rest2, Rest1)
    ->  split_string(Rest2, "", " \t\r\n", [Rest])
    ;   Rest = Rest1
    ),
    (   Rest == ""
    ->  true
    ;   sub_string(Rest, 0, 1, _, "%")
    ).

classify(Term, MaxDepth, Decision) :-
    (   \+ ground(Term)
    ->  Decision = error(format("variables are not accepted", []))
    ;   \+ depth_within(Term, MaxDepth)
    ->  Decision = error(format("term nested too deep (more than ~d)", [MaxDepth]))
    ;   atom(Term), system_request(Term)
    ->  Decision = system(Term)
    ;   domain_exog_action(Term)
    ->  Decision = action(Term)
    ;   Decision = error(format("not an exogenous action: ~q", [Term]))
    ).

%   domain_exog_action(+Action)
%
%   The loaded domain declares Action exogenous. A domain without any
%   exog_action/1 clause simply has none.
domain_exog_action(Action) :-
    catch(user:exog_action(Action),
          error(existence_error(procedure, _), _),
          fail),
    !.

decision_reply(system(Name), system, Text) :-
    atom_string(Name, Text).
decision_reply(action(Term), action, Text) :-
    format(string(Text), "~q", [Term]).
decision_reply(error(format(Format, Args)), error, Text) :-
    format(string(Raw), Format, Args),
    one_line(Raw, Text).

error_decision(error(syntax_error(Message), _), Decision) :-
    !,
    syntax_message(Message, Text),
    Decision = error(format("~w", [Text])).
error_decision(Error, error(format("rejected: ~w", [Text]))) :-
    message_to_text(Error, Text).

syntax_message(Message, Text) :-
    (   catch('$messages':translate_message(error(syntax_error(Message), _), Lines, []), _, fail)
    ->  lines_text(Lines, Text)
    ;   format(string(Text), "Syntax error: ~q", [Message])
    ).

message_to_text(Error, Text) :-
    (   catch('$messages':translate_message(Error, Lines, []), _, fail)
    ->  lines_text(Lines, Text)
    ;   format(string(Text), "~q", [Error])
    ).

%   lines_text(+MessageLines, -Text)
%
%   Render print_message/2 lines as one string (the reply is one line).
lines_text(Lines, Text) :-
    with_output_to(string(Raw), print_message_lines(current_output, '', Lines)),
    one_line(Raw, Text).

one_line(Raw, Text) :-
    split_string(Raw, "\n\r", " \t", Parts0),
    exclude(==(""), Parts0, Parts),
    atomic_list_concat(Parts, ' ', Atom),
    atom_string(Atom, Text).

%   bracket_depth(+Codes, +Open, +Max0, -Max)
%
%   Deepest nesting of ( [ { in the raw text, quotes ignored. Conservative
%   on purpose: it runs before the reader, whose recursion on the C stack
%   is what it protects.
bracket_depth([], _, Max, Max).
bracket_depth([C|Cs], Open0, Max0, Max) :-
    (   ( C == 0'( ; C == 0'[ ; C == 0'{ )
    ->  Open is Open0 + 1,
        Max1 is max(Max0, Open)
    ;   ( C == 0') ; C == 0'] ; C == 0'} )
    ->  Open is max(0, Open0 - 1),
        Max1 = Max0
    ;   Open = Open0,
        Max1 = Max0
    ),
    bracket_depth(Cs, Open, Max1, Max).

%   depth_within(+Term, +Max)
%
%   Term is no deeper than Max; operator chains such as `a:a:...` read
%   without brackets, and writeq/1 would recurse on them.
depth_within(Term, Max) :-
    Max >= 0,
    (   compound(Term)
    ->  (   Term = [Head|Tail]
        ->  Max1 is Max - 1,
            depth_within(Head, Max1),
            depth_within(Tail, Max)
        ;   Max1 is Max - 1,
            compound_name_arity(Term, _, Arity),
            args_within(1, Arity, Term, Max1)
        )
    ;   true
    ).

args_within(I, Arity, Term, Max) :-
    (   I > Arity
    ->  true
    ;   arg(I, Term, Arg),
        depth_within(Arg, Max),
        I1 is I + 1,
        args_within(I1, Arity, Term, Max)
    ).
