:- module(legacy_devices,
          [ device_manager/4,         % +Env, +Type, -Command, +Address
            standard_device/4,        % +Env, +Host, +Port, -Command
            device_command/2,         % +Command0, -Command
            device_bin_dir/1,         % -Dir
            device_name/2,            % +Env, -Name
            prolog_manager_dir/1,     % -Dir
            create_device_process/3,  % +Exe, +Args, +Options
            em_address/2,             % -Host, -Port
            environment_device/3      % ?Env, -Command, +Address
          ]).
/** <module> The standard devices of the legacy main files

Env/dev_managers.pl of the 2002-2015 system defined device_manager/4 for
its standard device managers, and main files define load_device/3 with
it. Here the standard names run indigologd's own device executables
(built next to the daemon): `simulator` is indigolog-simulator,
`virtual_wumpus` and `virtual_wumpus_silent` are indigolog-wumpus with the
world of the main file's wumpus_config/5, `elevator` is
indigolog-elevator. The device's output goes to the daemon's log: no
terminal is opened (device_command/2 strips the `xterm -e` a main file's
own command starts with).

The standard devices that need hardware (`rcx`, the Lego RCX; `er1`, the
ER1 robot) or a service that is not here (`internet`, `messenger(_)`,
`clima07(_)`, `javaswing`, `javaswings(_)`) are stood in for by
indigolog-simulator (`stand_in=NAME`): it says the real device is not
available, prints the actions and answers them, so the application runs
up to and past its first action. The Wumpus devices run indigolog-wumpus
with `rules=legacy`, the rules of the old env_wumpus (see
devices/wumpus/wumpus_world.hpp).

A main file's own command that runs another Prolog device manager
(`swipl ... -f env_x.pl host=H port=P`, `pl -b env_x.pl -e start`,
`swipl -t start dev_x.pl --host H --port P`, also from a 2024-25
load_device/3 clause through process_create/3) runs it unchanged under
indigologd's own env_gen/dev_gen (devices/prolog/run_manager.pl).

The directory of the executables is the environment variable
INDIGOLOGD_BIN when set, else the directory of the running daemon.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).

%!  device_manager(+Env, +Type, -Command, +Address) is semidet.
%
%   Command is the shell command that starts the standard device manager
%   Env (Type, the Prolog it ran on in the old system, `swi` or `ecl`,
%   does not matter) so that it connects to the environment manager at
%   Address = [Host, Port]. With Host or Port unbound or `null`, the
%   command has no address: the environment manager adds it. Fails, with
%   a warning, for a device indigologd does not have.
device_manager(Env, _Type, Command, [Host, Port]) :-
    (   standard_device(Env, Host, Port, Command)
    ->  true
    ;   print_message(warning,
                      format("legacy: no standard device manager `~w` in indigologd", [Env])),
        fail
    ).

%!  standard_device(+Env, ?Host, ?Port, -Command) is semidet.
%
%   Command starts indigologd's device for the standard name Env with
%   the environment manager at Host:Port (no address when unbound or
%   `null`). Used for 2002-2015 device_manager/4 and for the 2024-25
%   load_devices/1 names the daemon starts itself.
standard_device(Env, Host, Port, Command) :-
    device_name(Env, Name),
    once(device_executable(Name, Executable, Settings)),
    device_bin_dir(Dir),
    directory_file_path(Dir, Executable, Path),
    address_args(Host, Port, Address),
    append(Address, Settings, Args),
    maplist(shell_word, [Path|Args], Words),
    atomic_list_concat(Words, ' ', Command).

device_executable(simulator, 'indigolog-simulator', []).
device_executable(elevator, 'indigolog-elevator', []).
device_executable(virtual_wumpus, 'indigolog-wumpus', Settings) :-
    wumpus_settings(Settings0),
    append(Settings0, ['rules=legacy'], Settings).
device_executable(virtual_wumpus_silent, 'indigolog-wumpus', Settings) :-
    wumpus_settings(Settings0),
    append(Settings0, ['rules=legacy', 'quiet=1'], Settings).
device_executable(wumpus, 'indigolog-wumpus', Settings) :-
    wumpus_settings(Settings).
device_executable(Name, 'indigolog-simulator', [StandIn, NameArg]) :-
    stand_in_device(Name),
    format(atom(StandIn), "stand_in=~w", [Name]),
    format(atom(NameArg), "name=~w", [Name]).

%   Standard devices of the old systems whose real thing is not here.
stand_in_device(rcx).
stand_in_device(er1).
stand_in_device(internet).
stand_in_device(messenger).
stand_in_device(clima07).
stand_in_device(javaswing).
stand_in_device(javaswings).

%!  device_name(+Env, -Name) is semidet.
%
%   The name the environment manager knows device Env by: Env itself, or
%   the name of a compound one (`clima07([quiet])` is `clima07`).
device_name(Env, Name) :-
    (   atom(Env) -> Name = Env
    ;   compound(Env) -> functor(Env, Name, _)
    ).

address_args(Host, Port, []) :-
    (   var(Host) ; var(Port) ; Host == null ; Port == null ),
    !.
address_args(Host, Port, [Arg1, Arg2]) :-
    format(atom(Arg1), "host=~w", [Host]),
    format(atom(Arg2), "port=~w", [Port]).

%   The world of the Wumpus main file: wumpus_config(RunId, Size, PPits,
%   NoGolds, Scenario), as the old virtual_wumpus device read it.
wumpus_settings(Settings) :-
    (   current_predicate(user:wumpus_config/5),
        user:wumpus_config(RunId, Size, PPits, NoGolds, Scenario)
    ->  format(atom(Run), "~w", [RunId]),
        format(atom(Sc), "~w", [Scenario]),
        maplist(setting, [size-Size, ppits-PPits, nogolds-NoGolds, idrun-Run, idscenario-Sc],
                Settings)
    ;   Settings = []
    ).

setting(Key-Value, Arg) :-
    format(atom(Arg), "~w=~w", [Key, Value]).

shell_word(Word, Quoted) :-
    (   atom_codes(Word, Codes),
        forall(member(C, Codes), safe_code(C))
    ->  Quoted = Word
    ;   atomic_list_concat(Parts, '\'', Word),
        atomic_list_concat(Parts, '\'\\\'\'', Escaped),
        atomic_list_concat(['\'', Escaped, '\''], Quoted)
    ).

safe_code(C) :- code_type(C, alnum), !.
safe_code(C) :- memberchk(C, `/._-=:,+@%`).

%!  environment_device(?Env, -Command, +Address) is nondet.
%
%   load_environment(Env, Command, Address) of main files written before
%   load_device/3 had its name (the manual's examples).
environment_device(Env, Command, Address) :-
    current_predicate(user:load_environment/3),
    user:load_environment(Env, Command, Address).

%!  em_address(-Host, -Port) is semidet.
%
%   The address the application wants the environment manager at: its
%   em_address(Host, Port) (2024-25), or server_host/1 and server_port/1
%   (2002-2015; `localhost` when no host is given). Fails when the
%   application names no port (server_port(_): any free port).
em_address(Host, Port) :-
    (   application_fact(em_address(Host0, Port0))
    ->  true
    ;   application_fact(server_port(Port0)),
        (   application_fact(server_host(Host0))
        ->  true
        ;   Host0 = localhost
        )
    ),
    integer(Port0),
    Port0 > 0,
    Port = Port0,
    Host = Host0.

application_fact(Goal) :-
    functor(Goal, Name, Arity),
    current_predicate(user:Name/Arity),
    catch(user:Goal, _, fail),
    !.

%!  device_bin_dir(-Dir) is det.
%
%   Dir holds indigologd's device executables: $INDIGOLOGD_BIN, else the
%   directory of the running executable (the daemon).
device_bin_dir(Dir) :-
    (   getenv('INDIGOLOGD_BIN', Dir0), Dir0 \== ''
    ->  true
    ;   current_prolog_flag(executable, Exe),
        absolute_file_name(Exe, Abs),
        file_directory_name(Abs, Dir0)
    ),
    absolute_file_name(Dir0, Dir).

%!  device_command(+Command0, -Command) is det.
%
%   Command is what the daemon runs for a main file's own device command
%   Command0: without a leading terminal (`xterm ... -e`, with the
%   quotes around what it runs), and with the old Prolog device managers
%   of the standard devices (`Env/env_sim.pl`, `Env/env_wumpus.pl`)
%   replaced by indigologd's executables, keeping their `key=value`
%   arguments.
device_command(Command0, Command) :-
    text_atom(Command0, Atom0),
    without_terminal(Atom0, Atom1),
    (   old_manager(Atom1, Env)
    ->  kept_arguments(Atom1, Args),
        standard_device(Env, _, _, Base),
        atomic_list_concat([Base|Args], ' ', Command)
    ;   split_string(Atom1, " \t", " \t", Words0),
        exclude(==(""), Words0, Words1),
        maplist(atom_string, Words, Words1),
        prolog_manager_words(Words, New)
    ->  maplist(shell_word, New, Quoted),
        atomic_list_concat(Quoted, ' ', Command)
    ;   Command = Atom1
    ).

%!  prolog_manager_words(+Words, -NewWords) is semidet.
%
%   Words run a Prolog system (swipl, pl, eclipse) on a device manager
%   file; NewWords run that file under indigologd's env_gen/dev_gen,
%   keeping the manager's own arguments (`key=value`, `--key value`).
prolog_manager_words([Exe|Rest], [Swipl, Runner, '--', File|Args]) :-
    file_base_name(Exe, Base),
    memberchk(Base, [swipl, pl, 'swi-prolog', eclipse, xpce]),
    manager_arguments(Rest, none, File0, Args),
    File0 \== none,
    absolute_file_name(File0, File, [file_type(prolog), access(read), file_errors(fail)]),
    \+ old_manager(File, _),
    device_manager_file(File),
    swipl_executable(Swipl),
    prolog_manager_dir(Dir),
    directory_file_path(Dir, 'run_manager.pl', Runner).

manager_arguments([], File, File, []).
manager_arguments([Flag, Value|Rest], File0, File, Args) :-
    memberchk(Flag, ['-f', '-b', '-s', '-l']),
    !,
    (   File0 == none -> File1 = Value ; File1 = File0 ),
    manager_arguments(Rest, File1, File, Args).
manager_arguments([Flag, _|Rest], File0, File, Args) :-
    memberchk(Flag, ['-t', '-e', '-g']),
    !,
    manager_arguments(Rest, File0, File, Args).
manager_arguments(['--'|Rest], File0, File, Args) :-
    !,
    manager_arguments(Rest, File0, File, Args).
manager_arguments([Word|Rest], File0, File, Args) :-
    File0 == none,
    file_name_extension(_, pl, Word),
    !,
    manager_arguments(Rest, Word, File, Args).
manager_arguments([Word|Rest], File0, File, Args) :-
    (   sub_atom(Word, 0, 1, _, '-'), \+ sub_atom(Word, 0, 2, _, '--')
    ->  Args = More                       % another option of the old Prolog
    ;   Args = [Word|More]
    ),
    manager_arguments(Rest, File0, File, More).

%   A file written on env_gen (2002-2015) or dev_gen (2024-25): a
%   directive of it includes one of them.
device_manager_file(File) :-
    catch(read_file_to_string(File, Text, []), _, fail),
    split_string(Text, "\n", " \t\r", Lines),
    member(Line, Lines),
    sub_string(Line, 0, 2, _, ":-"),
    sub_string(Line, _, _, _, "include("),
    (   sub_string(Line, _, _, _, "env_gen")
    ;   sub_string(Line, _, _, _, "dev_gen")
    ),
    !.

swipl_executable(Swipl) :-
    (   absolute_file_name(path(swipl), Swipl, [access(execute), file_errors(fail)])
    ->  true
    ;   Swipl = swipl
    ).

%!  prolog_manager_dir(-Dir) is det.
%
%   devices/prolog/ of indigologd (run_manager.pl, env_gen.pl, dev_gen.pl,
%   device_lib.pl): $INDIGOLOGD_DEVICES_PROLOG when set, else next to this
%   file's prolog/ tree.
prolog_manager_dir(Dir) :-
    (   getenv('INDIGOLOGD_DEVICES_PROLOG', Dir0), Dir0 \== ''
    ->  true
    ;   module_property(legacy_devices, file(Here)),
        file_directory_name(Here, Legacy),
        file_directory_name(Legacy, Prolog),
        file_directory_name(Prolog, Root),
        directory_file_path(Root, 'devices/prolog', Dir0)
    ),
    absolute_file_name(Dir0, Dir).

%!  create_device_process(+Exe, +Args, +Options) is det.
%
%   process_create/3 as a 2024-25 load_device/3 clause calls it to start
%   its device manager: a terminal (`xterm -e`) is left out, and a Prolog
%   device manager runs under indigologd's dev_gen/env_gen.
create_device_process(Exe, Args, Options) :-
    exe_word(Exe, Word),
    maplist(arg_word, Args, Words0),
    (   memberchk(Word, [xterm, 'x-terminal-emulator', 'gnome-terminal', konsole]),
        append(_, ['-e'|Run], Words0), Run = [First|RunArgs]
    ->  Words1 = [First|RunArgs]
    ;   Words1 = [Word|Words0]
    ),
    (   prolog_manager_words(Words1, [NewExe|NewArgs])
    ->  true
    ;   Words1 = [NewExe|NewArgs]
    ),
    (   is_absolute_file_name(NewExe) -> Spec = NewExe ; Spec = path(NewExe) ),
    process_create(Spec, NewArgs, Options).

exe_word(path(E), W) :- !, file_base_name(E, W).
exe_word(E, W) :- atom(E), !, file_base_name(E, W).
exe_word(E, W) :- format(atom(W), "~w", [E]).

arg_word(A, W) :- ( atom(A) -> W = A ; format(atom(W), "~w", [A]) ).

text_atom(Text, Atom) :-
    (   is_list(Text)
    ->  atomic_list_concat(Text, ' ', Atom)
    ;   atom_string(Atom, Text)
    ).

without_terminal(Command0, Command) :-
    split_string(Command0, "", " \t", [Trimmed]),
    (   sub_string(Trimmed, 0, _, _, "xterm "),
        sub_string(Trimmed, Before, 4, _, " -e "),
        !,
        Start is Before + 4,
        sub_string(Trimmed, Start, _, 0, Rest0),
        split_string(Rest0, "", " \t", [Rest1]),
        unquoted(Rest1, Rest)
    ->  atom_string(Command, Rest)
    ;   atom_string(Command, Trimmed)
    ).

unquoted(Text, Inner) :-
    string_length(Text, Length),
    Length >= 2,
    sub_string(Text, 0, 1, _, Quote),
    memberchk(Quote, ["'", "\""]),
    sub_string(Text, _, 1, 0, Quote),
    !,
    Inner0Length is Length - 2,
    sub_string(Text, 1, Inner0Length, _, Inner).
unquoted(Text, Text).

old_manager(Command, Env) :-
    old_manager_file(File, Env),
    sub_atom(Command, _, _, _, File),
    !.

old_manager_file('env_sim', simulator).
old_manager_file('env_wumpus', virtual_wumpus).
old_manager_file('env_elevator', elevator).
old_manager_file('env_rcx', rcx).
old_manager_file('env_er1', er1).
old_manager_file('env_int', internet).
old_manager_file('env_mess', messenger).
old_manager_file('env_clima', clima07).
old_manager_file('env_java_swing', javaswing).

kept_arguments(Command, Args) :-
    split_string(Command, " \t", " \t", Words),
    include(key_value, Words, Strings),
    maplist(atom_string, Args, Strings).

key_value(Word) :-
    sub_string(Word, Before, 1, _, "="),
    Before > 0,
    \+ sub_string(Word, 0, 1, _, "-"),
    \+ sub_string(Word, 0, 1, _, "'").
