/*  The elevator of a six-floor building, in the 2024-25 syntax (basic
    action theory, projector eval_bat). Written for indigologd's tests.

    The car starts at floor 3 with the door closed; the buttons of floors
    2 and 5 are lit. Controls (control(Name)):
      dumb     go down to floor 1 reading every button on the way
               (sense_button(N)), serve those lit on the way up, stop
      smart    prioritized interrupts: serve the lowest call, else wait
               for an exogenous action (?(wait_exog_action));
               the 2024-25 system exogenous actions (debug_indi,
               halt_indi, ...) are served before them
*/

:- dynamic controller/1.

fl(N) :- between(1, 6, N).

fun_fluent(floor).
rel_fluent(light(N)) :- fl(N).
rel_fluent(door_open).

prim_action(up).
prim_action(down).
prim_action(open).
prim_action(close).
prim_action(off(N)) :- fl(N).
prim_action(sense_button(N)) :- fl(N).
exog_action(on(N)) :- fl(N).
prim_action(A) :- exog_action(A).

poss(up, and(floor < 6, neg(door_open))).
poss(down, and(floor > 1, neg(door_open))).
poss(open, neg(door_open)).
poss(close, door_open).
poss(off(N), and(floor = N, light(N))).
poss(sense_button(_), true).
poss(A, true) :- exog_action(A).

causes_val(up, floor, N, N is floor + 1).
causes_val(down, floor, N, N is floor - 1).
causes_true(open, door_open, true).
causes_false(close, door_open, true).
causes_false(off(N), light(N), true).
causes_true(on(N), light(N), true).

senses(sense_button(N), light(N)).

initially(floor, 3).
initially(door_open, false).
initially(light(N), V) :- fl(N), ( member(N, [2, 5]) -> V = true ; V = false ).

cache(_) :- fail.

proc(go(N), while(neg(floor = N), if(floor < N, up, down))).
proc(serve(N), [go(N), open, off(N), close]).
proc(control(dumb),
     [ while(floor > 1, [sense_button(floor), down]),
       sense_button(1),
       for(n, [1, 2, 3, 4, 5, 6], if(light(n), serve(n))) ]).

proc(control(smart),
     prioritized_interrupts(
         [ interrupt(n, light(n), serve(n)),
           interrupt(true, ?(wait_exog_action))
         ])).
