:- module(legacy_vanilla,
          [ vanilla_application/1,    % -File
            vanilla_device_command/3  % +Host, +Port, -Command
          ]).
/** <module> Applications of the vanilla interpreter

Files written for `Interpreters/indigolog-vanilla_swi` execute actions
themselves: they define execute(A, Sr) (Sr is the sensing outcome, the
value of the sensed fluent) and exog_occurs(L) (the exogenous actions that
occurred since it was last asked). The daemon runs them as a device named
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
    legacy_loader:loaded_by(vanilla, Loader),
    outermost(Loader, File).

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
    format(atom(Command), "'~w' '~w' host=~w port=~w 'app=~w'",
           [Swipl, Device, Host, Port, File]).
