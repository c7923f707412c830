/*  A main file of the 2002-2015 kind that asks the cycle to pause after
    every action: set_option(wait_step, 1), as ElevatorSim-BAT's main
    file does with 3. Two lamps switched on one after the other on the
    standard simulator device. Written for indigologd's tests.
*/
:- include('../../lib/systemvar').
:- ['../../Interpreters/indigolog'].
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/evalbat').
:- ['../../Env/dev_managers'].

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

lamp(hall).
lamp(porch).

% What the legacy projector asks of every domain, declared or not.
:- dynamic rel_fluent/1, cache/1, causes_true/3, causes_false/3.
fun_fluent(lit(L)) :- lamp(L).
prim_action(switch_on(L)) :- lamp(L).
poss(switch_on(L), lit(L) = no).
causes_val(switch_on(L), lit(L), yes, true).
initially(lit(L), no) :- lamp(L).

proc(main, [switch_on(hall), switch_on(porch)]).

:- set_option(wait_step, 1).
