/*  2002-2015 main file (written for indigologd's tests): the shooter agent
    with the standard virtual_wumpus device manager.
*/
:- include('../../lib/systemvar').
:- consult('../../Interpreters/indigolog').
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/evalbat').
:- ['../../Env/dev_managers'].
:- consult(shooter).

server_host(localhost).
server_port(_).
wumpus_config(indigolog(test), 4, 10, 1, random).

load_device(Env, Command, Address) :-
       member((Env, Type), [(virtual_wumpus, swi)]),
        (var(Address) -> Host = null, Port = null ; Address = [Host, Port]),
        device_manager(Env, Type, Command, [Host, Port]).

how_to_execute(Action, virtual_wumpus, Action).
translateExogAction(CodeAction, CodeAction).
translateSensing(_, SensorValue, SensorValue).
