/*  A legacy-style basic action theory (module user) for the projector
    tests: counters, robots with positions, objects held, a light sensed
    with senses/5, a cached temperature.
*/

:- dynamic roll_parameters/3.

robot(r1).
robot(r2).
obj(box).
obj(ball).
objs([box, ball]).

prim_fluent(count).
fun_fluent(pos(R)) :- robot(R).
fun_fluent(favourite).
fun_fluent(temp).
fun_fluent(mood).
fun_fluent(copied).
rel_fluent(holding(O)) :- obj(O).
rel_fluent(light_on).

prim_action(tick).
prim_action(move(R, _)) :- robot(R).
prim_action(pick(O)) :- obj(O).
prim_action(drop(O)) :- obj(O).
prim_action(reset_all).
prim_action(sense_pos(R)) :- robot(R).
prim_action(check_light).
prim_action(blur(R)) :- robot(R).
prim_action(heat).
prim_action(copy(_)).

poss(_, true).

causes_val(tick, count, V, V is count + 1).
causes_val(move(R, P), pos(R), P, true).
causes_val(reset_all, pos(_), base, true).
causes_val(heat, temp, T, T is temp + 1).
% The action's argument may itself be a fluent (copy(favourite)): the
% condition's form depends on what X is bound to.
causes_val(copy(X), copied, V, V = X).
causes_true(pick(O), holding(O), true).
causes_false(drop(O), holding(O), true).

senses(sense_pos(R), pos(R)).
senses(check_light, yes, light_on, true, true).
senses(check_light, no, light_on, false, true).

forget(blur(R), pos(R)).

cache(temp).

initially(count, 0).
initially(pos(R), base) :- robot(R).
initially(favourite, r2).
initially(temp, 20).
initially(copied, none).
initially(holding(_), false).
initially(light_on, false).

proc(busy, count > 2).
