:- module(legacy_vanilla,
          [ vanilla_application/1,    % -File
            vanilla_device_command/3  % +Host, +Port, -Command
          ]).
/** <module> Applications of the vanilla interpreter

Files written for `Interpreters/indigolog-vanilla_swi` execute actions
themselves: they define execute(A, Sr) (Sr is the sensing outcome, the
value of the sensed fluent) and exog_occurs(A) (an exogenous action, asked
before every step). They talked to the terminal: the device reads the
daemon's standard input. The daemon runs them as a device named
`vanilla`: vanilla_device.pl is a device manager process that loads the
same application and answers the environment manager with the file's own
execute/2, reporting what exog_occurs/1 gives after every action and
while idle. system/vanilla.pl gives the application the load_device/3
and how_to_execute/3 clauses that ask for that device.
*/

:- use_module(library(lists)).

%!  vanilla_application(-File) is semidet.
%
%   File is the outermost file of the application that loaded the vanilla
%   interpreter: the file the vanilla device loads.
vanilla_application(File) :-
    vanilla_loader(Loader),
    outermost(Loader, File),
    !.

% The file that named the interpreter by path, or that consulted the file
% standing for it (dir(indigolog_plain, F), consult(F) in 2024-25).
vanilla_loader(Loader) :-
    legacy_loader:loaded_by(vanilla, Loader).
vanilla_loader(Loader) :-
    legacy_loader:component_file(vanilla, System),
    source_file_property(System, load_context(_, Loader:_, _)),
    atom(Loader),
    exists_file(Loader).

outermost(File, Top) :-
    (   source_file_property(File, load_context(_, Parent:_, _)),
        atom(Parent),
        exists_file(Parent),
        \+ legacy_file(Parent)
    ->  outermost(Parent, Top)
    ;   Top = File
    ).

legacy_file(File) :-
    module_property(legacy_vanilla, file(Here)),
    file_directory_name(Here, Dir),
    sub_atom(File, 0, _, _, Dir).

%!  vanilla_device_command(+Host, +Port, -Command) is semidet.
%
%   Command starts the vanilla device for the application, connecting to
%   the environment manager at Host:Port.
vanilla_device_command(Host, Port, Command) :-
    vanilla_application(File),
    absolute_file_name(path(swipl), Swipl, [access(execute)]),
    module_property(legacy_vanilla, file(Here)),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, 'vanilla_device.pl', Device),
    terminal_input(Redirect),
    format(atom(Command), "'~w' '~w' host=~w port=~w 'app=~w'~w",
           [Swipl, Device, Host, Port, File, Redirect]).

%   The vanilla interpreter talked to the terminal: the device reads the
%   daemon's own standard input (devices otherwise get none), reopened
%   through /proc, when there is one.
terminal_input(Redirect) :-
    current_prolog_flag(pid, Pid),
    format(atom(Fd0), "/proc/~w/fd/0", [Pid]),
    (   catch(access_file(Fd0, read), _, fail)
    ->  format(atom(Redirect), " <'~w'", [Fd0])
    ;   Redirect = ''
    ).

:- multifile transfinal:interrupts_hook/2.

% The vanilla interpreters' prioritized_interrupts/1: start_interrupts,
% then the program's interrupts, highest priority first, then
% stop_interrupts; both are primitive actions of the application
% (system/vanilla.pl declares them), executed by its execute/2. There are
% no system interrupts.
transfinal:interrupts_hook(L, [start_interrupts, E]) :-
    legacy_loader:component_loaded(vanilla),
    foldr_pconc(L, E).

foldr_pconc([], stop_interrupts).
foldr_pconc([I|Is], pconc(I, E)) :-
    foldr_pconc(Is, E).
