:- module(legacy_entry,
          [ indigolog/0,
            indigolog/1,              % +E
            requested_program/1,      % -E
            system_exog_action/1      % ?A
          ]).
/** <module> How legacy main files start a program

A legacy main file starts its program by calling indigolog(E), usually
from a main/0 that asks the user which controller to run. In the daemon
the C++ cycle runs the program and the controller comes from
`--controller`: main/0 is never called (see loader.pl for
`:- initialization(main)`), and indigolog/1, when a file does call it
while loading, only records E as the program to run.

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
    catch(user:Body, _, fail),
    !.

:- multifile indigologd:program_hook/2.

% The program of a legacy application when the daemon's own choices give
% none: with no controller, what indigolog/1 recorded, or `control` (files
% run as ?- indigolog(control).); with controller C, the
% manual's convention `mainControl(C)`.
indigologd:program_hook('', E) :-
    requested_program(E).
indigologd:program_hook(C, mainControl(C)) :-
    C \== '',
    current_predicate(user:proc/2),
    user:proc(mainControl(C), _),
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
