/*  Main file of a 2002-2015 application (written for indigologd's tests)
    that leans on what the legacy evaluator gave applications in `user`:
    domain/2 and getdomain/2 in declarations, holds/2 and now/1 from a
    Prolog predicate, currently/2, library(libgraph) and a fluent with no
    initial value. The controllers write what
    they find as note(...) actions, run by the standard `simulator`.
*/
:- dynamic controller/1.

:- include('../../lib/systemvar').
:- use_module(library(libgraph)).
:- consult('../../Interpreters/indigolog').
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/evalbat').
:- consult(evallang).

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
