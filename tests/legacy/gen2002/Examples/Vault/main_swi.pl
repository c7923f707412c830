/*  Main file of the vault application (2002-2015 layout, possible-values
    projector eval_know, like the Wumpus agent). Written for indigologd's
    tests.
*/

:- include('../../lib/systemvar').
:- consult('../../Interpreters/indigolog').
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/eval_know').
:- ['../../Env/dev_managers'].
:- consult(vault).

server_port(_).
server_host(localhost).

load_device(Env, Command, Address) :-
    member((Env, Type), [(simulator, swi)]),
    (   var(Address)
    ->  Host = null, Port = null
    ;   Address = [Host, Port]
    ),
    device_manager(Env, Type, Command, [Host, Port]).

how_to_execute(Action, simulator, Action).

translateExogAction(CodeAction, Action) :- actionNum(Action, CodeAction).
translateSensing(_, SensorValue, SensorValue).
actionNum(X, X).

main :-
    write('Controller: '),
    read(N),
    indigolog(mainControl(N)).

:- set_option(debug_level, 0).
