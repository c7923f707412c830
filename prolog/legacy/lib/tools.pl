:- module(legacy_tools,
          [ report_message/2,         % +Type, +Message
            logging/2,                % +Type, +Message
            logging/3,                % +Type, +Format, +Args
            set_option/1,             % +Option
            set_option/2,             % +Option, +Value
            get_option/2,             % ?Option, ?Value
            concat_atom/2,            % +List, -Atom
            concat_atom/3,            % +List, +Separator, -Atom
            subv/4,                   % +Name, +X, +T, -T1
            get_integer/3,            % +Low, ?N, +High
            shuffle/2,                % +List, -Shuffled
            any_to_string/2,          % +Term, -String
            string_to_number/2,       % +Text, -Number
            catch_fail/2,             % :Goal, +Message
            catch_succ/2,             % :Goal, +Message
            replace_element/4,        % +List, +Old, +New, -List1
            type_prolog/1,            % -Type
            main_dir/1,               % -Dir
            root_indigolog/1,         % -Dir
            wait_exog_action/0,
            sensing_action/2,         % +A, -Outcomes
            reset_backquoted_string/0
          ]).
/** <module> The library legacy applications call

What the `lib/` of the 2002-2015 system (common.pl, tools_swi.pl,
systemvar.pl) and the 2024-25 `lib/utils.pl` gave every application, as
domain and main files call it: unqualified, in module `user` (this module
is imported there). Messages go to standard error, which is the daemon's
log.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module('../../transfinal/transfinal', [subv/4]).

:- meta_predicate
    catch_fail(0, +),
    catch_succ(0, +).

:- dynamic option_value/2.

option_value(debug_level, 0).
option_value(log_level, 1).
option_value(wait_step, 0).
option_value(type_em, thread).

                 /*******************************
                 *           MESSAGES           *
                 *******************************/

%!  report_message(+Type, +Message) is det.
%
%   Prints Message (text or any term) on standard error, as the legacy
%   system did: `system(N)` messages only when N is at most the
%   `debug_level` option, `program`, `user(N)`, `warning` and `error`
%   always. Never fails.
report_message(Type, Message) :-
    (   shown(Type)
    ->  message_label(Type, Label),
        text(Message, Text),
        format(user_error, "~w: ~w~n", [Label, Text])
    ;   true
    ).

shown(system(N)) :-
    !,
    option_value(debug_level, Level),
    number(N),
    N =< Level.
shown(_).

message_label(system(N), Label) :- !, format(atom(Label), "SYSTEM(~w)", [N]).
message_label(user(N), Label) :- !, format(atom(Label), "USER(~w)", [N]).
message_label(program, 'PROGRAM') :- !.
message_label(error, 'ERROR') :- !.
message_label(warning, 'WARNING') :- !.
message_label(Type, Label) :-
    (   compound(Type)
    ->  compound_name_arguments(Type, Name, Args),
        upcase_atom(Name, Upper),
        format(atom(Label), "~w~q", [Upper, Args])
    ;   upcase_atom(Type, Label)
    ).

text(Message, Text) :-
    (   is_list(Message), Message \== []
    ->  maplist(any_to_string, Message, Parts),
        atomic_list_concat(Parts, Text)
    ;   any_to_string(Message, Text)
    ).

%!  logging(+Type, +Message) is det.
%
%   The 2024-25 logging call: Type is `info`, `warning`, `error`,
%   `debug`, or carries a level and a subsystem (`info(5, app)`,
%   `system(3, em)`, `debug(2)`). A message with a level above the
%   `log_level` option (default 1) is not shown.
logging(Type, Message) :-
    (   logging_shown(Type)
    ->  print_logged(Type, Message)
    ;   true
    ).

%!  logging(+Type, +Format, +Args) is det.
%
%   logging/2 of the text format/3 makes of Format and Args.
logging(Type, Format, Args) :-
    format(string(Message), Format, Args),
    logging(Type, Message).

logging_shown(debug) :- !, option_value(log_level, L), number(L), L >= 5.
logging_shown(Type) :-
    compound(Type),
    arg(1, Type, Level),
    number(Level),
    !,
    option_value(log_level, L),
    number(L),
    Level =< L.
logging_shown(_).

print_logged(Type, Message) :-
    message_label(Type, Label),
    text(Message, Text),
    format(user_error, "~w: ~w~n", [Label, Text]).

                 /*******************************
                 *           OPTIONS            *
                 *******************************/

%!  set_option(+Option, +Value) is det.
%
%   Sets a system option of the legacy main files: `debug_level`,
%   `log_level`, `wait_step`, `type_em` (also spelled `type_EM`), ... The
%   daemon keeps them for report_message/2 and logging/2; options that
%   governed the old main cycle (the EM's threading) have no effect.
set_option(Option, Value) :-
    must_be(atom, Option),
    option_name(Option, Name),
    retractall(option_value(Name, _)),
    assertz(option_value(Name, Value)),
    note_option(Name).

% The C++ cycle reads the pause after each action from a Prolog flag
% (no query): wait_step's seconds, 0.0 when it is 0 or no number.
note_option(wait_step) :-
    !,
    option_value(wait_step, N),
    (   number(N), N > 0
    ->  Seconds is float(N)
    ;   Seconds = 0.0
    ),
    create_prolog_flag(indigologd_wait_step, Seconds, [type(float)]).
note_option(_).

option_name(Option, Name) :-
    downcase_atom(Option, Name).

%!  set_option(+Option) is det.
%
%   set_option(Option=Value) or set_option(Option(Value)); with a bare
%   atom, lists the options and their values on standard error, as the
%   old system did.
set_option(Option=Value) :-
    !,
    set_option(Option, Value).
set_option(Option) :-
    compound(Option),
    compound_name_arguments(Option, Name, [Value]),
    !,
    set_option(Name, Value).
set_option(_) :-
    forall(option_value(Name, Value),
           format(user_error, "option ~w = ~q~n", [Name, Value])).

%!  get_option(?Option, ?Value) is nondet.
%
%   Option has Value.
get_option(Option, Value) :-
    (   atom(Option)
    ->  option_name(Option, Name),
        option_value(Name, Value)
    ;   option_value(Option, Value)
    ).

                 /*******************************
                 *        TERMS AND TEXT        *
                 *******************************/

%!  concat_atom(+List, -Atom) is det.
%!  concat_atom(+List, +Separator, -Atom) is det.
%
%   Atom is the texts of List concatenated (with Separator between
%   them). With Atom and Separator given and List unbound, splits Atom.
concat_atom(List, Atom) :-
    atomic_list_concat(List, Atom).
concat_atom(List, Separator, Atom) :-
    atomic_list_concat(List, Separator, Atom).

%!  get_integer(+Low, ?N, +High) is nondet.
%
%   N is an integer from Low to High, in increasing order.
get_integer(Low, N, High) :-
    between(Low, High, N).

%!  shuffle(+List, -Shuffled) is det.
%
%   Shuffled is a random permutation of List.
shuffle(List, Shuffled) :-
    random_permutation(List, Shuffled).

%!  any_to_string(+Term, -String) is det.
%
%   String is the text of Term: the characters of an atom, string or
%   number, the write/1 text of any other term.
any_to_string(Term, String) :-
    (   string(Term)
    ->  String = Term
    ;   atomic(Term)
    ->  atom_string(Term, String)
    ;   format(string(String), "~w", [Term])
    ).

%!  string_to_number(+Text, -Number) is semidet.
%
%   Number is the number Text (a string, atom or code list) spells.
%   Fails when Text is no number.
string_to_number(Text, Number) :-
    (   is_list(Text)
    ->  string_codes(String, Text)
    ;   any_to_string(Text, String)
    ),
    catch(number_string(Number, String), error(syntax_error(_), _), fail).

%!  replace_element(+List, +Old, +New, -List1) is det.
%
%   List1 is List with every element equal to Old replaced by New.
replace_element([], _, _, []).
replace_element([X|Xs], Old, New, [Y|Ys]) :-
    (   X == Old
    ->  Y = New
    ;   Y = X
    ),
    replace_element(Xs, Old, New, Ys).

%!  catch_fail(:Goal, +Message) is semidet.
%
%   Runs Goal once; an exception is reported with Message and the call
%   fails. The daemon's interrupt of a step is not the application's
%   exception: it goes on and ends the step (here and in catch_succ/2).
catch_fail(Goal, Message) :-
    catch(Goal, Error, (report_exception(Message, Error), fail)),
    !.

%!  catch_succ(:Goal, +Message) is det.
%
%   Runs Goal once; an exception is reported with Message, and the call
%   succeeds whether Goal succeeded, failed or raised.
catch_succ(Goal, Message) :-
    (   catch(Goal, Error, (report_exception(Message, Error), true))
    ->  true
    ;   true
    ).

report_exception(_, Error) :-
    Error = indigologd_interrupt(_),
    !,
    throw(Error).
report_exception(Message, Error) :-
    message_to_codes(Error, Codes),
    report_message(warning, [Message, ' ', Codes]).

message_to_codes(Error, Text) :-
    (   catch(message_to_codes_(Error, Text), _, fail)
    ->  true
    ;   format(string(Text), "~q", [Error])
    ).

message_to_codes_(Error, Text) :-
    '$messages':translate_message(Error, Lines, []),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

                 /*******************************
                 *           SYSTEM             *
                 *******************************/

%!  sensing_action(+A, -Outcomes) is semidet.
%
%   A is a sensing action of the domain (the 2024-25 projector's test,
%   used by main files: `how_to_execute(A, simulator, sense(A)) :-
%   sensing_action(A, _).`), with possible Outcomes.
sensing_action(A, Outcomes) :-
    nonvar(A),
    projector:sensing(A, Outcomes).

%!  wait_exog_action is det.
%
%   The 2024-25 idle test `?(wait_exog_action)` (as in `interrupt(true,
%   ?(wait_exog_action))`): blocks until an exogenous action arrives. In
%   the daemon that arrival interrupts the step blocked here (as does a
%   request to stop); the cycle puts the action in the history and
%   computes the step again, which sees what the legacy interpreter saw
%   once the test had succeeded. Never returns by itself.
wait_exog_action :-
    repeat,
    sleep(3600),
    fail.

%!  reset_backquoted_string is det.
%
%   The old ECLiPSe compatibility directive of main files: back-quoted
%   text is already a code list in SWI-Prolog; nothing to do.
reset_backquoted_string.

%!  type_prolog(-Type) is det.
%
%   The Prolog the application runs on: `swi`.
type_prolog(swi).

%!  main_dir(-Dir) is det.
%!  root_indigolog(-Dir) is det.
%
%   Dir is the root the legacy files name the system's files from
%   (ending in `/`): prolog/legacy/ of indigologd.
main_dir(Dir) :-
    module_property(legacy_tools, file(File)),
    file_directory_name(File, LibDir),
    file_directory_name(LibDir, Root),
    atom_concat(Root, /, Dir).

root_indigolog(Dir) :-
    main_dir(Dir).
