:- module(legacy_entry,
          [ indigolog/0,
            indigolog/1,              % +E
            requested_program/1,      % -E
            choose_controller/1,      % +Text
            wait_step/1,              % -Seconds
            system_exog_action/1      % ?A
          ]).
/** <module> How legacy main files start a program

A legacy main file starts its program by calling indigolog(E), usually
from a main/0 that asks the user which controller to run. In the daemon
the C++ cycle runs the program and the controller comes from
`--controller`: main/0 is never called (see loader.pl for
`:- initialization(main)`), and indigolog/1, when a file does call it
while loading, only records E as the program to run.

Some main files choose in Prolog, not by a naming convention: main/0
reads the controller from the terminal (Elevator-Vanilla's `dumb` or
`smart`), or the entry point is a predicate of its own (CLIMA's `golog1`
... `boss`, which set the agent's identity before `indigolog`).
choose_controller/1, called by the daemon after loading and before the
devices start, runs that logic with the `--controller` text as the
terminal's answer (see choose_controller/1).

The system exogenous actions of both generations (`halt`, `abort`,
`pause`, `reset`, `debug`; `halt_indi`, `end_indi`, `break_indi`,
`debug_indi`, `wait_indi(N)`, `wait_exog`) are exogenous actions of every
application that loads a legacy interpreter, as they were.
*/

:- use_module(library(lists)).

:- dynamic requested/1.

%!  indigolog is det.
%!  indigolog(+E) is det.
%
%   Records E (`main`, that is `proc(main, _)`, for indigolog/0) as the
%   program the cycle runs when no `--controller` or `--program` is given.
%   The last call wins.
indigolog :-
    indigolog(main).
indigolog(E) :-
    retractall(requested(_)),
    assertz(requested(E)).

%!  requested_program(-E) is semidet.
%
%   E is the program the application asked for with indigolog/1.
requested_program(E) :-
    requested(E),
    !.

%!  system_exog_action(?A) is nondet.
%
%   A is a system exogenous action the application does not declare
%   itself (so that no action is declared twice).
system_exog_action(A) :-
    system_exog(A),
    \+ declared_by_domain(A).

system_exog(halt).
system_exog(abort).
system_exog(pause).
system_exog(reset).
system_exog(debug).
system_exog(halt_indi).
system_exog(end_indi).
system_exog(break_indi).
system_exog(debug_indi).
system_exog(wait_indi(_)).
system_exog(wait_exog).

declared_by_domain(A) :-
    clause(user:exog_action(A), Body),
    Body \= legacy_entry:system_exog_action(_),
    catch(user:Body, error(_, _), fail),
    !.

%!  choose_controller(+Text) is det.
%
%   Runs what the application's own entry logic does with the controller
%   Text (the `--controller` value), so that what it records (indigolog/1,
%   asserted facts such as the agent's identity) is in place before the
%   devices start and the program is chosen:
%
%     - Text names a predicate of the application with no arguments
%       (`golog1`, `boss`, `main_smart`) that is no program: it is called;
%     - else, when main/0 reads from the terminal (read/1,2,
%       read_term/2,3 in its clauses) and no program is named for Text
%       by the daemon's conventions (`control(C)`, `mainControl(C)`, a
%       procedure C): main/0 is called, reading Text as the answer
%       (`Text.`; end of file after it).
%
%   The call's standard output goes to standard error (the log); what it
%   reads comes from Text alone. A main/0 that asks again (the answer was
%   not one of its choices) or an error ends the call with a warning:
%   the daemon's own conventions then choose, as without this.
choose_controller(Text) :-
    retractall(entry_ran(_)),
    (   catch(term_string(C, Text), _, fail),
        entry_goal(C, Goal)
    ->  run_entry(Goal, Text, C)
    ;   true
    ).

:- dynamic entry_ran/1.

entry_goal(C, user:C) :-
    atom(C),
    application_predicate(C),
    \+ user_proc(C),
    !.
entry_goal(C, user:main) :-
    \+ named_program(C),
    application_predicate(main),
    reads_terminal(main),
    !.

% The daemon's conventions already name a program for C: main/0 need not
% be asked (it may well want another answer, a number say).
named_program(C) :-
    (   user_proc(control(C))
    ;   user_proc(mainControl(C))
    ;   user_proc(C)
    ),
    !.

application_predicate(Name) :-
    current_predicate(user:Name/0),
    \+ predicate_property(user:Name, imported_from(_)),
    predicate_property(user:Name, file(_)).

reads_terminal(Name) :-
    catch(clause(user:Name, Body), _, fail),
    sub_term(Goal, Body),
    callable(Goal),
    reading_goal(Goal),
    !.

reading_goal(read(_)).
reading_goal(read(_, _)).
reading_goal(read_term(_, _)).
reading_goal(read_term(_, _, _)).

run_entry(Goal, Text, C) :-
    format(string(Answer), "~w.~n", [Text]),
    print_message(informational, format("legacy: running ~q for --controller ~w", [Goal, Text])),
    retractall(requested(_)),
    (   catch(answering(Answer, Goal, Result), Error, Result = error(Error))
    ->  true
    ;   Result = failed
    ),
    (   Result == true
    ->  assertz(entry_ran(C))
    ;   print_message(warning, format("legacy: ~q did not take --controller ~w (~q)",
                                      [Goal, Text, Result]))
    ).

% Goal runs with Answer as its terminal input and standard error as its
% output. A goal that keeps reading past the end of its input (a prompt
% that asks again) is stopped by the inference limit.
answering(Answer, Goal, Result) :-
    open_string(Answer, In),
    stream_property(OldIn, alias(user_input)),
    current_input(OldCur),
    current_output(OldOut),
    setup_call_cleanup(
        ( set_stream(In, alias(user_input)), set_input(In), set_output(user_error) ),
        call_with_inference_limit(once(Goal), 10_000_000, Limit),
        ( set_stream(OldIn, alias(user_input)), set_input(OldCur), set_output(OldOut),
          close(In) )),
    (   Limit == inference_limit_exceeded
    ->  Result = asked_again
    ;   Result = true
    ).

%!  wait_step(-Seconds:float) is det.
%
%   The pause the legacy cycle made after executing each domain action:
%   the `wait_step` option (set_option(wait_step, N)), 0.0 when unset, 0
%   or no number. legacy_tools:set_option/2 keeps it in the flag
%   `indigologd_wait_step`, which the C++ cycle reads after every executed
%   action.
wait_step(Seconds) :-
    (   current_prolog_flag(indigologd_wait_step, S)
    ->  Seconds = S
    ;   Seconds = 0.0
    ).

:- multifile indigologd:program_hook/2.

% The program of a legacy application when the daemon's own choices give
% none: with no controller, what indigolog/1 recorded, or `control` (files
% run as ?- indigolog(control).); with controller C, the
% manual's convention `mainControl(C)`.
indigologd:program_hook('', E) :-
    requested_program(E).
% With controller C, the program the entry logic recorded for it.
indigologd:program_hook(C, E) :-
    C \== '',
    entry_ran(_),
    requested_program(E),
    !.
indigologd:program_hook(C, mainControl(C)) :-
    C \== '',
    current_predicate(user:proc/2),
    user:proc(mainControl(C), _),
    !.
% A Prolog agent (a FLUX main file: main/0 is a Prolog loop executing
% actions itself): its main/0 runs as a program of its own (agent.pl).
indigologd:program_hook('', legacy_prolog_agent(Goal)) :-
    legacy_agent:agent_application(Goal),
    !.
indigologd:program_hook('', control) :-
    legacy_loader:component_loaded(indigolog),
    \+ user_proc(main),
    user_proc(control),
    !.
indigologd:program_hook('', _) :-
    \+ user_proc(main),
    controllers(Controllers),
    Controllers \== [],
    print_message(error, format("legacy: no proc(main, _); choose a controller \c
                                 with --controller, one of ~q", [Controllers])),
    fail.

user_proc(Name) :-
    current_predicate(user:proc/2),
    user:proc(Name, _),
    !.

%   The controllers a main/0 of either generation would offer.
controllers(Controllers) :-
    (   current_predicate(user:proc/2)
    ->  findall(C, ( user:proc(P, _), controller_name(P, C) ), Cs),
        list_to_set(Cs, Controllers)
    ;   Controllers = []
    ).

controller_name(control(C), C).
controller_name(mainControl(C), C).

:- multifile transfinal:system_interrupt/1.

% The 2024-25 system exogenous actions as system interrupts of
% prioritized_interrupts/1, next to their 2002-2015 twins: they end,
% pause or show the run the same way.
transfinal:system_interrupt(interrupt(haveExecuted(A), Exec)) :-
    legacy_loader:component_loaded(indigolog),
    indi_request(A, Exec).

indi_request(halt_indi, halt_exec).
indi_request(end_indi, halt_exec).
indi_request(break_indi, break_exec).
indi_request(debug_indi, debug_exec).

:- multifile indigologd:request_alias/2.

% The cycle drops a handled debug or pause request from the history,
% under either name.
indigologd:request_alias(debug, debug_indi).
indigologd:request_alias(pause, break_indi).
