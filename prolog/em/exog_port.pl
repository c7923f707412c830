:- module(exog_port,
          [ exog_line/3,              % +Line, -Kind, -Text
            exog_line/4,              % +Line, -Kind, -Text, +Options
            plain_line_kind/2,        % +Term, -Kind
            system_request/1,         % ?Name
            line_functors/2           % +Line, -NameArities
          ]).
/** <module> One line of the exogenous-event port, read as data

The exogenous port (docs/exog-port.md) hands every line it receives to
exog_line/3. The line is read with SWI-Prolog's own reader as *data*: the
term is never called, it may not hold variables, and its nesting and length
are bounded before and after reading, because the reader and writeq/1
recurse on the C stack and a hostile line must cost an error reply, not the
thread. The decision is returned as plain text so the C++ side never has to
look inside a term.

SWI-Prolog never frees a functor (a name with an arity) once the reader has
made it, so a client sending lines full of names never seen before would
grow the daemon for as long as it runs, whether the lines are accepted or
not. The port therefore has a budget of new functors for the whole run
(`max_new_functors`): a line that would make more than what is left is
refused before it is read. Applications whose exogenous actions carry
ever-new compound data get the budget's worth; nothing else ever needs it.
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
%     - max_new_functors(+N)  functors no line had made before, over the
%       whole run (default 100000)
exog_line(Line, Kind, Text) :-
    exog_line(Line, Kind, Text, []).

exog_line(Line, Kind, Text, Options) :-
    must_be(list, Options),
    (   memberchk(max_length(MaxLength), Options) -> true ; MaxLength = 65536 ),
    (   memberchk(max_depth(MaxDepth), Options) -> true ; MaxDepth = 256 ),
    (   memberchk(max_new_functors(MaxNew), Options) -> true ; MaxNew = 100000 ),
    (   catch(decide(Line, limits(MaxLength, MaxDepth, MaxNew), Decision0),
              Error,
              error_decision(Error, Decision0))
    ->  Decision = Decision0
    ;   Decision = error(format("unreadable line", []))
    ),
    decision_reply(Decision, Kind, Text).

%!  plain_line_kind(+Term, -Kind) is semidet.
%
%   The decision exog_line/4 makes for a line that is Term's writeq/1 text,
%   for the plain lines the C++ side reads itself (daemon/cycle/plain_term_line.hpp:
%   ground, made of names and integers without layout, functors that exist
%   already): Kind is `system` or `action`. Fails where exog_line/4 is to
%   decide: an error, or a functor that is an operator (writeq/1 writes
%   `dynamic a`, not `dynamic(a)`, so the line is not the canonical text).
plain_line_kind(Term, Kind) :-
    \+ operator_functor(Term),
    (   atom(Term), system_request(Term)
    ->  Kind = system
    ;   domain_exog_action(Term)
    ->  Kind = action
    ).

operator_functor(Term) :-
    compound(Term),
    compound_name_arity(Term, Name, Arity),
    (   Arity =< 2,
        current_op(_, _, user:Name)
    ->  true
    ;   arg(_, Term, Arg),
        operator_functor(Arg)
    ).

decide(Line, limits(MaxLength, MaxDepth, MaxNew), Decision) :-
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
    ;   new_functors(Line, New),
        read_within_budget(Line, New, MaxNew, MaxDepth, Decision)
    ).

read_within_budget(Line, New, MaxNew, MaxDepth, Decision) :-
    (   \+ within_functor_budget(New, MaxNew)
    ->  Decision = error(format("too many names never seen before (the port's budget of ~D new functors is spent)",
                                [MaxNew]))
    ;   catch(read_line_term(Line, Term, Decision0), Error, (spend(New), throw(Error)))
    ->  spend(New),
        (   nonvar(Decision0)
        ->  Decision = Decision0
        ;   classify(Term, MaxDepth, Decision)
        )
    ;   spend(New),
        fail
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

%   new_functors(+Line, -New): the functors Line names that do not exist yet.
new_functors(Line, New) :-
    (   sub_string(Line, _, _, _, "(")
    ->  line_functors(Line, Functors),
        include(new_functor, Functors, New0),
        sort(New0, New)
    ;   New = []
    ).

new_functor(Name/Arity) :-
    \+ current_functor(Name, Arity).

%   within_functor_budget(+New, +Max): making New leaves the run's budget
%   of new functors unspent.
within_functor_budget([], _) :- !.
within_functor_budget(New, Max) :-
    length(New, Count),
    flag(exog_port_new_functors, Spent, Spent),
    Spent + Count =< Max.

%   spend(+New): what of New the reader made is spent, whether the line
%   was then accepted or not (a line that did not read made nothing).
spend([]) :- !.
spend(New) :-
    include(current_functor_of, New, Made),
    length(Made, Count),
    flag(exog_port_new_functors, Spent, Spent + Count).

current_functor_of(Name/Arity) :-
    current_functor(Name, Arity).

%!  line_functors(+Line, -NameArities) is det.
%
%   The Name/Arity of every compound written in functional notation in
%   Line (a name, quoted or not, right before `(`), as the reader would
%   make them; quoted atoms, strings and `0'c` are skipped. Operators and
%   lists make functors that exist already.
line_functors(Line, Functors) :-
    string_codes(Line, Codes),
    phrase(functors(Functors), Codes).

functors(Fs) --> [C], { C == 0'' }, !, quoted(C, Name), opening(Name, Fs).
functors(Fs) --> [C], { C == 0'" ; C == 0'` }, !, quoted(C, _), functors(Fs).
functors(Fs) --> "0'", [_], !, functors(Fs).
functors(Fs) --> [C], { code_type(C, csymf), \+ code_type(C, digit) }, !,
    symbol_rest(Cs), { atom_codes(Name, [C|Cs]) }, opening(Name, Fs).
functors(Fs) --> [C], { symbol_char(C) }, !,
    symbol_chars(Cs), { atom_codes(Name, [C|Cs]) }, opening(Name, Fs).
functors(Fs) --> [_], !, functors(Fs).
functors([]) --> [].

%   opening(+Name, -Functors): Name directly before `(` is a functor;
%   its arity is the number of arguments up to the matching `)`.
opening(Name, [Name/Arity|Fs]) --> "(", !, { true },
    arguments_ahead(Arity), functors(Fs).
opening(_, Fs) --> functors(Fs).

arguments_ahead(Arity, Rest, Rest) :-
    count_arguments(Rest, 0, 0, false, Arity).

%   count_arguments(+Codes, +Depth, +Commas, +Seen, -Arity): commas at
%   depth 0 until the closing bracket; Seen: a non-layout code so far
%   (`f()` has no argument).
count_arguments([], _, Commas, Seen, Arity) :-
    arity_of(Commas, Seen, Arity).
count_arguments([C|Cs], Depth, Commas, Seen, Arity) :-
    (   ( C == 0'' ; C == 0'" ; C == 0'` )
    ->  skip_quoted(Cs, C, Rest),
        count_arguments(Rest, Depth, Commas, true, Arity)
    ;   ( C == 0'( ; C == 0'[ ; C == 0'{ )
    ->  Depth1 is Depth + 1,
        count_arguments(Cs, Depth1, Commas, true, Arity)
    ;   ( C == 0') ; C == 0'] ; C == 0'} )
    ->  (   Depth =:= 0
        ->  arity_of(Commas, Seen, Arity)
        ;   Depth1 is Depth - 1,
            count_arguments(Cs, Depth1, Commas, true, Arity)
        )
    ;   C == 0',, Depth =:= 0
    ->  Commas1 is Commas + 1,
        count_arguments(Cs, Depth, Commas1, true, Arity)
    ;   code_type(C, space)
    ->  count_arguments(Cs, Depth, Commas, Seen, Arity)
    ;   count_arguments(Cs, Depth, Commas, true, Arity)
    ).

arity_of(Commas, Seen, Arity) :-
    (   Seen == true
    ->  Arity is Commas + 1
    ;   Arity = 0
    ).

skip_quoted([], _, []).
skip_quoted([C|Cs], Quote, Rest) :-
    (   C == 0'\\
    ->  ( Cs = [_|Cs1] -> skip_quoted(Cs1, Quote, Rest) ; Rest = [] )
    ;   C == Quote
    ->  ( Cs = [Quote|Cs1] -> skip_quoted(Cs1, Quote, Rest) ; Rest = Cs )
    ;   skip_quoted(Cs, Quote, Rest)
    ).

%   quoted(+Quote, -Name): the text up to the closing quote (doubled
%   quotes and escapes kept as written: a name with escapes is counted
%   under its raw text, which can only overcount).
quoted(Quote, Name) --> quoted_codes(Quote, Codes), { atom_codes(Name, Codes) }.

quoted_codes(Quote, [Quote|Cs]) --> [Quote, Quote], !, quoted_codes(Quote, Cs).
quoted_codes(Quote, []) --> [Quote], !.
quoted_codes(Quote, [0'\\, C|Cs]) --> [0'\\, C], !, quoted_codes(Quote, Cs).
quoted_codes(Quote, [C|Cs]) --> [C], !, quoted_codes(Quote, Cs).
quoted_codes(_, []) --> [].

symbol_rest([C|Cs]) --> [C], { code_type(C, csym) }, !, symbol_rest(Cs).
symbol_rest([]) --> [].

symbol_chars([C|Cs]) --> [C], { symbol_char(C) }, !, symbol_chars(Cs).
symbol_chars([]) --> [].

symbol_char(C) :-
    memberchk(C, `+-*/\\^<>=~:.?@#&$`).
