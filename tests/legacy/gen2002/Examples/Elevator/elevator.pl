/*  The elevator of a six-floor building, in the 2002-2015 syntax (basic
    action theory, projector evalbat). Written for indigologd's tests.

    The car starts at floor 3; the call buttons of floors 2 and 5 are lit.
    Controllers (mainControl(N)):
      1  serve the lit floors, lowest first, and park at floor 1
      2  read every call button (look(N)), serve those lit, wait for a
         call unless one came meanwhile, serve it, park
      3  prioritized interrupts: serve calls, else wait; the system's
         `halt` exogenous action ends it
*/

:- dynamic controller/1.

fl(N) :- get_integer(1, N, 6).

prim_fluent(floor).
prim_fluent(light(N)) :- fl(N).

prim_action(up).
prim_action(down).
exog_action(on(N)) :- fl(N).

prim_action(open).
prim_action(close).
prim_action(off(N)) :- fl(N).
prim_action(look(N)) :- fl(N).
prim_action(A) :- exog_action(A).

poss(up, floor < 6).
poss(down, floor > 1).
poss(open, true).
poss(close, true).
poss(off(N), and(floor = N, light(N) = on)).
poss(look(_), true).
poss(A, true) :- exog_action(A).

causes_val(up, floor, N, N is floor + 1).
causes_val(down, floor, N, N is floor - 1).
causes_val(off(N), light(N), off, true).
causes_val(on(N), light(N), on, true).

senses(look(N), light(N)).

cache(_) :- fail.

initially(floor, 3).
initially(light(N), V) :- fl(N), ( member(N, [2, 5]) -> V = on ; V = off ).

proc(go_floor(N), while(neg(floor = N), if(floor < N, up, down))).
proc(serve_floor(N), [go_floor(N), open, off(N), close]).
proc(serve_a_call, pi(n, fl, [?(light(n) = on), serve_floor(n)])).
proc(calls_left, some(n, fl, light(n) = on)).
proc(park, [go_floor(1), open]).

proc(mainControl(1), [while(calls_left, serve_a_call), park]).

proc(mainControl(2),
     [ for(n, fl, [look(n), if(light(n) = on, serve_floor(n))]),
       while(neg(calls_left), wait),
       serve_a_call,
       park ]).

proc(mainControl(3),
     prioritized_interrupts(
         [ interrupt(n, light(n) = on, serve_floor(n)),
           interrupt(true, wait)
         ])).

proc(main, mainControl(N)) :- controller(N), !.
