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
    assertion(C == '/opt/indigo/bin/indigolog-wumpus host=127.0.0.1 port=9 size=8 ppits=10 nogolds=1 \'idrun=indigolog(default)\' idscenario=random').

test(unknown_device, [fail]) :-
    with_output_to(string(_), user:device_manager(rcx, ecl, _, [h, 1])).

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
