:- module(legacy_devices,
          [ device_manager/4,         % +Env, +Type, -Command, +Address
            standard_device/4,        % +Env, +Host, +Port, -Command
            device_command/2,         % +Command0, -Command
            device_bin_dir/1,         % -Dir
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
    atom(Env),
    device_executable(Env, Executable, Settings),
    device_bin_dir(Dir),
    directory_file_path(Dir, Executable, Path),
    address_args(Host, Port, Address),
    append(Address, Settings, Args),
    maplist(shell_word, [Path|Args], Words),
    atomic_list_concat(Words, ' ', Command).

device_executable(simulator, 'indigolog-simulator', []).
device_executable(elevator, 'indigolog-elevator', []).
device_executable(virtual_wumpus, 'indigolog-wumpus', Settings) :-
    wumpus_settings(Settings).
device_executable(virtual_wumpus_silent, 'indigolog-wumpus', Settings) :-
    wumpus_settings(Settings).
device_executable(wumpus, 'indigolog-wumpus', Settings) :-
    wumpus_settings(Settings).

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
    ;   Command = Atom1
    ).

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

kept_arguments(Command, Args) :-
    split_string(Command, " \t", " \t", Words),
    include(key_value, Words, Strings),
    maplist(atom_string, Args, Strings).

key_value(Word) :-
    sub_string(Word, Before, 1, _, "="),
    Before > 0,
    \+ sub_string(Word, 0, 1, _, "-"),
    \+ sub_string(Word, 0, 1, _, "'").
