% The standard devices of legacy main files and their own device commands.
:- use_module('../../../prolog/indigologd').

:- begin_tests(legacy_devices, [setup(setenv('INDIGOLOGD_BIN', '/opt/indigo/bin')),
                                cleanup(unsetenv('INDIGOLOGD_BIN'))]).

test(simulator) :-
    user:device_manager(simulator, swi, C, [localhost, 8001]),
    assertion(C == '/opt/indigo/bin/indigolog-simulator host=localhost port=8001').

test(simulator_without_address) :-
    user:device_manager(simulator, ecl, C, [null, null]),
    assertion(C == '/opt/indigo/bin/indigolog-simulator').

test(virtual_wumpus_takes_the_world_of_the_main_file,
     [ setup(assertz(user:wumpus_config(indigolog(default), 8, 10, 1, random))),
       cleanup(retractall(user:wumpus_config(_, _, _, _, _))) ]) :-
    user:device_manager(virtual_wumpus_silent, swi, C, ['127.0.0.1', 9]),
    assertion(C == '/opt/indigo/bin/indigolog-wumpus host=127.0.0.1 port=9 size=8 ppits=10 nogolds=1 \'idrun=indigolog(default)\' idscenario=random rules=legacy quiet=1').

test(virtual_wumpus_plays_the_legacy_rules,
     [ setup(assertz(user:wumpus_config(indigolog(default), 8, 10, 1, random))),
       cleanup(retractall(user:wumpus_config(_, _, _, _, _))) ]) :-
    user:device_manager(virtual_wumpus, swi, C, ['127.0.0.1', 9]),
    assertion(sub_atom(C, _, _, 0, ' rules=legacy')).

test(unknown_device, [fail]) :-
    with_output_to(string(_), user:device_manager(teleporter, ecl, _, [h, 1])).

test(hardware_devices_are_stood_in_for) :-
    forall(member(Env-Name, [rcx-rcx, er1-er1, internet-internet, javaswing-javaswing,
                             clima07([quiet, debug(0)])-clima07, messenger([quiet])-messenger,
                             javaswings(2)-javaswings]),
           ( user:device_manager(Env, swi, C, [h, 1]),
             format(atom(Tail), "indigolog-simulator host=h port=1 stand_in=~w name=~w", [Name, Name]),
             assertion(sub_atom(C, _, _, 0, Tail)) )),
    user:device_manager(rcx, eclipse, C1, [h, 1]),
    assertion(C1 == '/opt/indigo/bin/indigolog-simulator host=h port=1 stand_in=rcx name=rcx').

test(old_hardware_manager_command_stood_in_for) :-
    legacy_devices:device_command('xterm -e eclipse -g 10M host=h port=1 -b /x/Env/env_rcx.pl -e start', C),
    assertion(C == '/opt/indigo/bin/indigolog-simulator stand_in=rcx name=rcx host=h port=1').

test(prolog_manager_runs_under_our_env_gen) :-
    legacy_devices:prolog_manager_dir(Dir),
    directory_file_path(Dir, '../../tests/legacy/devices/gen2002/Env/env_beacon.pl', File0),
    absolute_file_name(File0, File),
    format(atom(Cmd0), "xterm -e \"swipl -t start -f ~w host=h port=1 mode=strict\"", [File]),
    legacy_devices:device_command(Cmd0, C),
    directory_file_path(Dir, 'run_manager.pl', Runner),
    format(atom(Tail), " ~w -- ~w host=h port=1 mode=strict", [Runner, File]),
    assertion(sub_atom(C, _, _, 0, Tail)).

test(prolog_program_that_is_no_manager_unchanged) :-
    legacy_devices:prolog_manager_dir(Dir),
    directory_file_path(Dir, '../../tests/unit/em/devices/legacy_device.pl', File0),
    absolute_file_name(File0, File),
    format(atom(Cmd0), "swipl ~w host=h port=1", [File]),
    legacy_devices:device_command(Cmd0, C),
    assertion(C == Cmd0).

test(device_names) :-
    legacy_devices:device_name(clima07([quiet]), N1), assertion(N1 == clima07),
    legacy_devices:device_name(rcx, N2), assertion(N2 == rcx).

test(load_device_of_the_manual,
     [ setup(assertz((user:load_device(Env, Command, Address) :-
                          member((Env, Type), [(simulator, swi)]),
                          ( var(Address) -> Host = null, Port = null ; Address = [Host, Port] ),
                          user:device_manager(Env, Type, Command, [Host, Port])))),
       cleanup(abolish(user:load_device/3)) ]) :-
    execution_info:requested_devices('127.0.0.1', 4000, Devices),
    assertion(Devices == [device(simulator, legacy,
                                 '/opt/indigo/bin/indigolog-simulator host=127.0.0.1 port=4000')]).

test(xterm_dropped) :-
    legacy_devices:device_command('xterm -e my_device host=h port=1', C),
    assertion(C == 'my_device host=h port=1').

test(xterm_options_and_quotes_dropped) :-
    legacy_devices:device_command("xterm -geometry 80x20 -title Sim -e 'robot --host h --port 2'", C),
    assertion(C == 'robot --host h --port 2').

test(old_simulator_manager_is_ours) :-
    legacy_devices:device_command('xterm -e "pl host=localhost port=8000 -b ../../Env/env_sim.pl -e start debug=1"', C),
    assertion(C == '/opt/indigo/bin/indigolog-simulator host=localhost port=8000 debug=1').

test(command_without_terminal_unchanged) :-
    legacy_devices:device_command([robot, 'host=h', 'port=3'], C),
    assertion(C == 'robot host=h port=3').

test(em_address_any_port,
     [ setup(assertz(user:server_port(_))), cleanup(abolish(user:server_port/1)), fail ]) :-
    legacy_devices:em_address(_, _).

test(em_address_server_port,
     [ setup(( assertz(user:server_port(8020)), assertz(user:server_host('10.0.0.2')) )),
       cleanup(( abolish(user:server_port/1), abolish(user:server_host/1) )) ]) :-
    legacy_devices:em_address(H, P),
    assertion(H-P == '10.0.0.2'-8020).

test(em_address_2024, [ setup(assertz(user:em_address(localhost, 8000))),
                        cleanup(abolish(user:em_address/2)) ]) :-
    legacy_devices:em_address(H, P),
    assertion(H-P == localhost-8000).

test(load_environment_of_the_manual,
     [ setup(( assertz((user:load_environment(Env, Command, Address) :-
                            member((Env, Type), [(simulator, ecl)]),
                            ( var(Address) -> Host = null, Port = null ; Address = [Host, Port] ),
                            user:device_manager(Env, Type, Command, [Host, Port]))),
               assertz((user:load_device(Env, Command, Address) :-
                            legacy_devices:environment_device(Env, Command, Address))) )),
       cleanup(( abolish(user:load_environment/3), abolish(user:load_device/3) )) ]) :-
    execution_info:requested_devices('127.0.0.1', 4001, Devices),
    assertion(Devices == [device(simulator, legacy,
                                 '/opt/indigo/bin/indigolog-simulator host=127.0.0.1 port=4001')]).

:- end_tests(legacy_devices).
