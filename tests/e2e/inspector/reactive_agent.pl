% A reactive agent for the inspector's tests: it waits; a press(R) on a
% room's switch makes it toggle that room's light. The fluents change with
% each press and each switch, so a snapshot after each step shows them move.
:- discontiguous prim_action/1, poss/2.
room(kitchen).
room(hall).

prim_fluent(light(R)) :- room(R).
prim_fluent(pressed(R)) :- room(R).
prim_fluent(switched).
initially(light(R), off) :- room(R).
initially(pressed(R), false) :- room(R).
initially(switched, 0).

exog_action(press(R)) :- room(R).
prim_action(A) :- exog_action(A).
poss(A, true) :- exog_action(A).

prim_action(switch_on(R)) :- room(R).
prim_action(switch_off(R)) :- room(R).
poss(switch_on(R), light(R) = off).
poss(switch_off(R), light(R) = on).

causes_val(press(R), pressed(R), true, true).
causes_val(switch_on(R), light(R), on, true).
causes_val(switch_off(R), light(R), off, true).
causes_val(switch_on(R), pressed(R), false, true).
causes_val(switch_off(R), pressed(R), false, true).
causes_val(switch_on(_), switched, N, N is switched + 1).
causes_val(switch_off(_), switched, N, N is switched + 1).

proc(main, prioritized_interrupts(
               [ interrupt(r, and(pressed(r) = true, light(r) = off), switch_on(r)),
                 interrupt(r, and(pressed(r) = true, light(r) = on), switch_off(r)),
                 interrupt(true, wait)
               ])).
