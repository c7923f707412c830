/*  Main file of a Wumpus application in the 2002-2015 layout: the system
    by relative path, the possible-values projector (eval_know), our own
    Wumpus agent, and the standard device manager `virtual_wumpus`, which
    takes the world from wumpus_config/5. Written for indigologd's tests.
*/

:- include('../../lib/systemvar').
:- consult('../../Interpreters/indigolog').
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/eval_know').
:- ['../../Env/dev_managers'].
:- consult('../../../../../domains/wumpus/wumpus').

server_port(_).
server_host(localhost).

% The world: run id, size, pit probability (%), golds, scenario.
wumpus_config(indigolog(test), 6, 10, 1, random).

load_device(virtual_wumpus_silent, Command, [Host, Port]) :-
    device_manager(virtual_wumpus_silent, swi, Command, [Host, Port]).

how_to_execute(Action, virtual_wumpus_silent, Action) :-
    prim_action(Action),
    \+ exog_action(Action).

translateExogAction(CodeAction, CodeAction).
translateSensing(_, SensorValue, SensorValue).

main :-
    writeln('Which controller?'),
    read(N),
    indigolog(N).
