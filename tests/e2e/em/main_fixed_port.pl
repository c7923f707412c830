% A 2002-2015 style main file that wants its environment manager at a fixed
% port (server_port/1), here given by the test in EM_PORT; the simulator
% device is started with that address.
:- consult('../../../domains/elevator/elevator').

server_host(localhost).
server_port(Port) :- getenv('EM_PORT', Text), atom_number(Text, Port).

load_device(simulator, Command, [Host, Port]) :-
    device_manager(simulator, swi, Command, [Host, Port]).

how_to_execute(Action, simulator, Action).
