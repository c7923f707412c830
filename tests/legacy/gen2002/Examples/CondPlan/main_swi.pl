/*  Conditional planning in a 2002-2015 main file: searchc/1 finds a plan
    that looks at a door first (peek senses door_open) and branches on
    what it will see (branch/1); the plan then runs online, on the
    standard simulator device, which answers peek. Written for
    indigologd's tests.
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

% What the legacy projector asks of every domain, declared or not.
:- dynamic rel_fluent/1, cache/1, causes_true/3, causes_false/3, fun_fluent/1.

prim_fluent(door_open).
prim_fluent(inside).
prim_action(peek).
prim_action(knock).
prim_action(enter).
senses(peek, door_open).
poss(peek, true).
poss(knock, neg(door_open = true)).
poss(enter, inside = false).
causes_val(knock, door_open, true, true).
causes_val(enter, inside, true, true).
initially(door_open, false).
initially(inside, false).

proc(get_in, [peek, branch(door_open),
              if(door_open = true, enter, [knock, enter])]).
proc(main, searchc(get_in, 'getting in')).
