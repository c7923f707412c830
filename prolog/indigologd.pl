:- module(indigologd,
          [ load_application/2,       % +Files, -Errors
            main_program/3,           % +Controller, +Program, -E
            message_text/2,           % +Message, -Text
            history_without/3,        % +History, +Action, -History1
            load_checks/0,
            application_sources/1     % -Files
          ]).
/** <module> The daemon's entry into Prolog

indigologd loads this file into its embedded engine before anything else.
It brings in the language (transfinal), the projector interface and the
execution information, and gives the C++ cycle the few helpers it needs to
load an application and pick the program to run. The cycle itself is C++.
*/

:- use_module(library(lists)).
% Imported, not autoloaded: the first autoload of a run reads SWI's
% library index (~9 ms of a start).
:- use_module(library(error), [must_be/2]).
:- use_module(library(apply), [maplist/2]).
:- use_module(transfinal/transfinal, []).
:- use_module(eval/projector, []).
:- use_module(em/execution_info, []).
:- use_module(legacy/legacy, []).
:- use_module(daemon/halt, []).
:- use_module(daemon/run_snapshot, []).
:- use_module(daemon/library_index, []).
:- use_module(daemon/autoload_guard, []).
% The exogenous port's line check (its thread loads it too, for a test
% engine of its own): in the saved state, the first line does not pay
% for compiling it.
:- use_module(em/exog_port, []).
:- dynamic checks_loaded/0, source_dir/1.
% check/check (--check, controllers, why a run failed, --sensing) is loaded
% by load_checks/0 when first needed: most runs start without it.
:- prolog_load_context(directory, Dir), retractall(source_dir(_)), assertz(source_dir(Dir)).

%!  load_checks is det.
%
%   Loads the modules of check/ (what indigologd tells the user about an
%   application: --check, --controller, why a run failed, --sensing
%   scripts) unless loaded already. The C++ side calls it before it calls
%   any of them, so that a run that needs none starts without them.
load_checks :-
    checks_loaded,
    !.
load_checks :-
    with_mutex(indigologd_checks,
               (   checks_loaded
               ->  true
               ;   source_dir(Dir),
                   directory_file_path(Dir, 'check/check', File),
                   use_module(File, []),
                   assertz(checks_loaded)
               )).

%!  application_sources(-Files:list(atom)) is det.
%
%   Files are the source files loaded so far that are the application's:
%   every file loaded since load_application/2 began but indigologd's own
%   Prolog (this directory, which stands in for the legacy systems' files
%   too) and SWI-Prolog's libraries, sorted. The journal's identity hashes
%   them (docs/journal.md).
application_sources(Files) :-
    source_dir(Own),
    current_prolog_flag(home, Home),
    findall(File,
            ( source_file(File),
              \+ loaded_before_application(File),
              \+ under(File, Own),
              \+ under(File, Home),
              exists_file(File)
            ),
            Files0),
    sort(Files0, Files).

under(File, Dir) :-
    atom_concat(Dir, '/', Prefix),
    sub_atom(File, 0, _, _, Prefix).

:- dynamic collecting_load_errors/0, loaded_before_application/1.

%!  load_application(+Files:list, -Errors:list(string)) is det.
%
%   Consults Files into module `user`, in order. Errors is the text of
%   every error Prolog reported while loading (syntax errors with
%   file:line, exceptions in directives, missing files), in the order they
%   were reported. Warnings are printed as usual and are not errors.
load_application(Files, Errors) :-
    must_be(list, Files),
    retractall(loaded_before_application(_)),
    forall(source_file(File), assertz(loaded_before_application(File))),
    nb_setval(indigologd_load_errors, []),
    setup_call_cleanup(
        assertz(collecting_load_errors),
        maplist(load_user_file, Files),
        retractall(collecting_load_errors)),
    nb_getval(indigologd_load_errors, Reversed),
    reverse(Reversed, Errors).

load_user_file(File) :-
    catch(user:consult(File), Error, note_load_error(Error)).

note_load_error(Error) :-
    message_text(Error, Text),
    remember_load_error(Text).

remember_load_error(Text) :-
    nb_getval(indigologd_load_errors, Seen),
    nb_setval(indigologd_load_errors, [Text|Seen]).

:- multifile user:message_hook/3.
% While loading, errors are collected (and so not printed twice): the C++
% side reports them and exits with the load-error status.
user:message_hook(Message, error, _Lines) :-
    collecting_load_errors,
    message_text(Message, Text),
    remember_load_error(Text).

%!  message_text(+Message, -Text:string) is det.
%
%   Text is what print_message/2 would print for Message (an exception or
%   a message term), without the "ERROR: " prefix; the writeq text of
%   Message when Prolog has no translation for it.
message_text(Message, Text) :-
    catch(translated_message(Message, Text), _, fail),
    !.
message_text(Message, Text) :-
    format(string(Text), "~q", [Message]).

translated_message(Message, Text) :-
    message_to_codes(Message, Codes),
    string_codes(Text0, Codes),
    split_string(Text0, "", "\n ", [Text]).

message_to_codes(Message, Codes) :-
    '$messages':translate_message(Message, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

%!  main_program(+Controller, +Program, -E) is det.
%
%   E is the program the daemon runs. Program, when not '', is the text
%   of a program given on the command line. Otherwise, with a Controller
%   text other than '', `controller(C)` is asserted in `user` (legacy
%   files choose their main with it) and E is `proc(control(C), E)` of the
%   newer generation when the domain has one, else `proc(main, E)`, else
%   what program_hook/2 gives for C. Without either, E is what
%   program_hook/2 gives for '', else the body of `proc(main, E)`. Raises
%   an existence error when the domain has no such program.
main_program(_, Program, E) :-
    Program \== '',
    !,
    term_string(E, Program).
main_program(Controller, '', E) :-
    Controller \== '',
    !,
    term_string(C, Controller),
    select_controller(C),
    (   user_proc(control(C), E0)
    ->  E = E0
    ;   user_proc(main, E0)
    ->  E = E0
    ;   program_hook(C, E0)
    ->  E = E0
    ;   main_proc(E)
    ).
main_program('', '', E) :-
    (   program_hook('', E0)
    ->  E = E0
    ;   main_proc(E)
    ).

%!  program_hook(+Controller, -E) is semidet.
%
%   Multifile: a layer loaded with the daemon (prolog/legacy/) names the
%   program E an application asks for in its own way, for Controller
%   (a term, or '' when none was given).
:- multifile program_hook/2.

select_controller(C) :-
    catch(dynamic(user:controller/1), error(permission_error(_, _, _), _), true),
    catch(retractall(user:controller(_)), error(permission_error(_, _, _), _), true),
    assertz(user:controller(C)).

main_proc(E) :-
    (   user_proc(main, E0)
    ->  E = E0
    ;   existence_error(procedure, proc(main, '_'))
    ).

user_proc(Name, Body) :-
    current_predicate(user:proc/2),
    user:proc(Name, Body),
    !.

%!  history_without(+History, +Action, -History1) is det.
%
%   History1 is History with every occurrence of Action removed, and of
%   the requests request_alias/2 names the same: the cycle drops a handled
%   `debug` or `pause` request so that its system interrupt does not fire
%   again. The projector forgets them too, had they been rolled past.
history_without(History, Action, History1) :-
    exclude(same_request(Action), History, History1),
    forall(request_name(Action, Name), projector:forget_executed(Name)).

request_name(Action, Action).
request_name(Action, Alias) :-
    request_alias(Action, Alias).

same_request(Action, A) :-
    (   A == Action
    ->  true
    ;   request_alias(Action, Alias),
        A == Alias
    ).

%!  request_alias(?Request, ?Alias) is nondet.
%
%   Multifile: Alias is another name of the system request Request (the
%   2024-25 names, given by prolog/legacy/).
:- multifile request_alias/2.
