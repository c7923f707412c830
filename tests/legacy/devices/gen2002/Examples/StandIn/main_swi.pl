/*  A 2002-2015 main file (written for indigologd's tests) in the shape of
    the robot examples (ElevatorLego-BAT, Delivery-BAT): it asks for the
    standard `rcx` device (the Lego RCX brick, not here: indigologd's
    simulator stands in for it) and the `simulator`, and routes actions with
    how_to_execute/3 to `rcx` and to `internet`, which it never started.
    The domain is indigologd's elevator, controller 1 (serve 2 and 5, park).

    The old environment manager's rule: the first how_to_execute/3 clause
    whose device runs; else the simulator.
*/
:- include('../../lib/systemvar').
:- consult('../../Interpreters/indigolog').
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/evalbat').
:- ['../../Env/dev_managers'].
:- consult('../../../../../../domains/elevator/elevator').

server_host(localhost).
server_port(_).

load_device(Env, Command, Address) :-
        member((Env, Type), [(simulator, swi), (rcx, eclipse)]),
        (var(Address) -> Host = null, Port = null ; Address = [Host, Port]),
        device_manager(Env, Type, Command, [Host, Port]).

% open and close through the internet (not started): they fall back to
% the simulator; up and down go to the brick; off(N) has no clause.
how_to_execute(Action, internet, Action) :- member(Action, [open, close]).
how_to_execute(Action, rcx, Code) :- member(Action-Code, [up-10, down-11]).
how_to_execute(open, rcx, 12).

translateExogAction(CodeAction, CodeAction).
translateSensing(_, SensorValue, SensorValue).
