/*  The elevator: indigologd's own example domain, in the legacy syntax
    (basic action theory, everything in module user).

    Floors 1..6. The elevator starts at floor 3 with the call buttons of
    floors 2 and 5 lit. Controllers (proc mainControl(N)), chosen by
    asserting controller(N) (indigologd --controller N):
      1  serve the lit floors, lowest first, with pi/while; park at 1
         (the default: needs no sensing and no exogenous action)
      2  search: serve the lit floors in the order that moves least
      3  prioritized interrupts: alarm (smoke), temperature and fan
         (heat/cold), calls (on(N)), parking; stops when nothing is left.
         Under prioritized_interrupts the exogenous `reset` is also the
         system's reset: the program restarts from the initial situation
      4  sense every call button with look(N), serve those lit, park
      5  searchn: serve and park along a planned path that survives
         rolling forward, planning again when a call arrives
*/

:- dynamic controller/1.
:- discontiguous proc/2.

fl(N) :- between(1, 6, N).
budgets(L) :- numlist(0, 30, L).

fun_fluent(floor).
fun_fluent(light(N)) :- fl(N).
fun_fluent(temp).
fun_fluent(door).
fun_fluent(moves).
rel_fluent(fan).
rel_fluent(alarm).

prim_action(up).
prim_action(down).
prim_action(open).
prim_action(close).
prim_action(off(N)) :- fl(N).
prim_action(look(N)) :- fl(N).
prim_action(ring).
prim_action(toggle).
prim_action(A) :- exog_action(A).

exog_action(on(N)) :- fl(N).
exog_action(heat).
exog_action(cold).
exog_action(smoke).
exog_action(reset).

poss(up, floor < 6).
poss(down, floor > 1).
poss(open, door = closed).
poss(close, door = open).
poss(off(N), and(floor = N, light(N) = on)).
poss(look(_), true).
poss(ring, alarm).
poss(toggle, true).
poss(A, true) :- exog_action(A).

causes_val(up, floor, N, N is floor + 1).
causes_val(down, floor, N, N is floor - 1).
causes_val(up, moves, M, M is moves + 1).
causes_val(down, moves, M, M is moves + 1).
causes_val(open, door, open, true).
causes_val(close, door, closed, true).
causes_val(off(N), light(N), off, true).
causes_val(on(N), light(N), on, true).
causes_val(heat, temp, T, T is temp + 1).
causes_val(cold, temp, T, T is temp - 1).
causes_true(toggle, fan, neg(fan)).
causes_true(smoke, alarm, true).
causes_false(toggle, fan, fan).
causes_false(reset, alarm, true).

senses(look(N), light(N)).

cache(_) :- fail.

initially(floor, 3).
initially(light(N), V) :- fl(N), ( memberchk(N, [2, 5]) -> V = on ; V = off ).
initially(temp, 0).
initially(door, closed).
initially(moves, 0).
initially(fan, false).
initially(alarm, false).

proc(too_hot, temp > 2).
proc(too_cold, temp < -2).
proc(some_call, some(n, fl, light(n) = on)).

proc(go_floor(N), while(neg(floor = N), if(floor < N, up, down))).
proc(serve_floor(N), [go_floor(N), open, off(N), close]).
proc(park, [go_floor(1), open]).
proc(serve_any, pi(n, fl, [?(light(n) = on), serve_floor(n)])).

% Controller 1: lowest lit floor first, then park.
proc(mainControl(1), [while(some_call, serve_any), park]).

% Controller 2: the first budget b for which serving all calls and
% parking moves at most b floors.
proc(mainControl(2), search(least_motion)).
proc(least_motion,
     pi(m0, [ ?(m0 = moves),
              pi(b, budgets, [ while(some_call, serve_any), park,
                               ?(moves - m0 =< b) ]) ])).

% Controller 3: interrupts, highest priority first.
proc(mainControl(3), prioritized_interrupts(Interrupts)) :-
    elevator_interrupts(Interrupts).

elevator_interrupts([ interrupt(alarm, ring),
                      interrupt(and(too_hot, neg(fan)), toggle),
                      interrupt(and(too_cold, fan), toggle),
                      interrupt(n, light(n) = on, serve_floor(n)),
                      interrupt(neg(floor = 1), down)
                    ]).

% Controller 6: controller 3 as a service. With nothing to do it waits for
% an exogenous action (on(N), heat, cold, smoke, ... over the exogenous
% port or from the building device) and runs until `halt`.
proc(mainControl(6), prioritized_interrupts(Interrupts)) :-
    elevator_interrupts(Reactive),
    append(Reactive, [interrupt(true, wait)], Interrupts).

% Controller 4: sense each call button, serve the lit ones, park.
proc(mainControl(4),
     [ for(n, fl, [look(n), if(light(n) = on, serve_floor(n))]), park ]).

% Controller 5: searchn over serving and parking; a call arriving
% meanwhile makes it plan again from where it is.
proc(mainControl(5), searchn([while(some_call, serve_any), park], [])).

proc(main, mainControl(N)) :- controller(N), !.
proc(main, mainControl(1)).
