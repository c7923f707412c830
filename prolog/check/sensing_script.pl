:- module(sensing_script,
          [ read_sensing_script/2,    % +File, -Pairs
            script_line/3             % +Text, -Action, -Outcome
          ]).
/** <module> The `--sensing` script, read with the Prolog reader

One `Action Outcome` pair per line, each a Prolog term: `look(3) on`,
`check_pot 'very low'`, `scan f(x, y)`, `count [1, 2]`. Blank lines and
lines starting with `%` or `#` are skipped. The script is read once the
domain is loaded, so that each action can be checked to be a sensing
action of the domain (projector:sensing/2, what the cycle asks); the
pairs go to the internal device as the text the cycle writes them in.
*/

:- use_module(library(lists)).
:- use_module(library(readutil)).
:- use_module('../eval/projector', [sensing/2]).

%!  read_sensing_script(+File, -Pairs:list) is det.
%
%   Pairs are pair(Line, ActionText, OutcomeText), in file order, the
%   texts written with writeq. Raises `sensing_script(File:Line, Why)`
%   (a string) for the first line that is no pair of terms, has words
%   after the outcome, or names an action that is not a sensing action
%   of the domain.
read_sensing_script(File, Pairs) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "", Lines),
    numbered(Lines, 1, Numbered),
    foldl(script_pair(File), Numbered, Pairs0, []),
    Pairs = Pairs0.

numbered([], _, []).
numbered([L|Ls], N, [N-L|NLs]) :-
    N1 is N + 1,
    numbered(Ls, N1, NLs).

% A difference list of the pairs, one per line that is not skipped.
script_pair(File, N-Line0, Pairs, Rest) :-
    split_string(Line0, "", " \t\r", [Line]),
    (   ( Line == "" ; sub_string(Line, 0, 1, _, "%") ; sub_string(Line, 0, 1, _, "#") )
    ->  Pairs = Rest
    ;   (   script_line(Line, A, O)
        ->  true
        ;   why_not_pair(Line, Why),
            throw(sensing_script(File:N, Why))
        ),
        (   catch(sensing(A, _), _, fail)
        ->  true
        ;   format(string(Why), "~q is not a sensing action of the domain (no senses/2 or senses/5 for it)", [A]),
            throw(sensing_script(File:N, Why))
        ),
        format(string(AT), "~q", [A]),
        format(string(OT), "~q", [O]),
        Pairs = [pair(N, AT, OT)|Rest]
    ).

:- multifile prolog:message//1.

prolog:message(sensing_script(File:Line, Why)) -->
    [ '~w:~w: ~w'-[File, Line, Why] ].

%!  script_line(+Text, -Action, -Outcome) is semidet.
%
%   Text is `Action Outcome`: split at the first blank outside quotes and
%   brackets where both sides are one term each. The outcome may contain
%   blanks inside its own brackets or quotes (`f(x, y)`, `'very low'`).
script_line(Text, A, O) :-
    string_codes(Text, Codes),
    top_blanks(Codes, Splits),
    member(At, Splits),
    sub_string(Text, 0, At, _, Left),
    sub_string(Text, At, _, 0, Right0),
    split_string(Right0, "", " \t", [Right]),
    Right \== "",
    one_term(Left, A),
    one_term(Right, O),
    callable(A),
    !.

one_term(Text, T) :-
    catch(term_string(T, Text, [syntax_errors(quiet)]), _, fail),
    ground(T).

% The offsets of the blanks at bracket depth 0, outside quotes.
top_blanks(Codes, Splits) :-
    top_blanks(Codes, 0, 0, none, Splits).

top_blanks([], _, _, _, []).
top_blanks([C|Cs], I, D, Q, Splits) :-
    I1 is I + 1,
    (   Q \== none
    ->  ( C == Q -> Q1 = none ; Q1 = Q ), D1 = D, Splits = Splits1
    ;   memberchk(C, `'"\``)
    ->  Q1 = C, D1 = D, Splits = Splits1
    ;   memberchk(C, `([{`)
    ->  Q1 = none, D1 is D + 1, Splits = Splits1
    ;   memberchk(C, `)]}`)
    ->  Q1 = none, D1 is D - 1, Splits = Splits1
    ;   D =:= 0, memberchk(C, ` \t`)
    ->  Q1 = none, D1 = D, Splits = [I|Splits1]
    ;   Q1 = none, D1 = D, Splits = Splits1
    ),
    top_blanks(Cs, I1, D1, Q1, Splits1).

% Why a line is not `Action Outcome`.
why_not_pair(Line, Why) :-
    string_codes(Line, Codes),
    top_blanks(Codes, Splits),
    (   Splits == []
    ->  format(string(Why), "expected `Action Outcome`, found only `~w`", [Line])
    ;   Splits = [At|_],
        sub_string(Line, 0, At, _, Left),
        one_term(Left, _),
        sub_string(Line, At, _, 0, Right0),
        split_string(Right0, "", " \t", [Right]),
        \+ one_term(Right, _),
        string_codes(Right, RCodes),
        top_blanks(RCodes, [_|_])
    ->  format(string(Why), "extra words after the outcome in `~w`: expected `Action Outcome`", [Line])
    ;   format(string(Why), "`~w` does not read as `Action Outcome` (two Prolog terms)", [Line])
    ).
