/*  Main file of a 2002-2015 application (written for indigologd's tests)
    on the possible-values evaluator (eval_know): rejects/5 laws that speak
    of the value they reject, holds/2 ("possibly true") and now/1 from a
    Prolog predicate, currently/2. The controller writes what it finds as
    note(...) actions, run by the standard `simulator`, which is asked for
    the sensing outcomes.
*/
:- dynamic controller/1.

:- include('../../lib/systemvar').
:- consult('../../Interpreters/indigolog').
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/eval_know').
:- consult(knowlang).

server_port(_).

:- ['../../Env/dev_managers'].
load_device(Env, Command, Address) :-
    member((Env, Type), [(simulator, swi)]),
    (   var(Address)
    ->  Host = null, Port = null
    ;   Address = [Host, Port]
    ),
    device_manager(Env, Type, Command, [Host, Port]).

how_to_execute(Action, simulator, Action).
translateExogAction(CodeAction, CodeAction).
translateSensing(_, SensorValue, SensorValue).

main :-
    retractall(controller(_)),
    write('Which controller? '),
    read(N),
    assert(controller(N)),
    indigolog.
