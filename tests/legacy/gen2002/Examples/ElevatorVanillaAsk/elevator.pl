/*  The plainest elevator for the vanilla interpreter: no sensing, no
    exogenous events; the world is whoever answers the interpreter's own
    ask_execute/2 (here nobody needs to: no action senses). Written for
    indigologd's tests.

    run: ?- indigolog(control).
*/

:- ['../../Interpreters/indigolog-vanilla_swi'].

execute(A, Sr) :- ask_execute(A, Sr).
exog_occurs(_) :- fail.

fl(N) :- N = 1 ; N = 2 ; N = 3 ; N = 4.

prim_action(down).
prim_action(up).
prim_action(off(N)) :- fl(N).
prim_action(open).
prim_action(close).

prim_fluent(floor).
prim_fluent(light(N)) :- fl(N).

causes_val(up, floor, N, N is floor + 1).
causes_val(down, floor, N, N is floor - 1).
causes_val(off(N), light(N), off, true).

poss(down, floor > 1).
poss(up, floor < 4).
poss(off(N), and(floor = N, light(N) = on)).
poss(open, true).
poss(close, true).

initially(floor, 2).
initially(light(1), off).
initially(light(2), off).
initially(light(3), on).
initially(light(4), on).

proc(go_floor(N), while(neg(floor = N), if(floor < N, up, down))).
proc(serve_floor(N), [go_floor(N), off(N)]).
proc(control, [while(some(n, fl, light(n) = on), pi(n, fl, [?(light(n) = on), serve_floor(n)])),
               go_floor(1), open]).
