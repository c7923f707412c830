/*  A room for the vanilla interpreter: a fan that follows the
    temperature, a door that is looked at when someone knocks. Written for
    indigologd's tests (the entry points of a vanilla main file, its
    prioritized interrupts and its terminal I/O).

    Everything comes from the terminal, through the interpreter's own
    ask_execute/2 and ask_exog_occurs/1: before every step an exogenous
    action (or nil), and the outcome of check_door (open or closed).
*/
execute(A, Sr) :- ask_execute(A, Sr).
exog_occurs(A) :- ask_exog_occurs(A).

prim_action(fan(S)) :- member(S, [on, off]).
prim_action(beep).
prim_action(check_door).

exog_action(warmer).
exog_action(cooler).
exog_action(knock).

prim_fluent(temp).
prim_fluent(fan).
prim_fluent(knocked).
prim_fluent(door).

causes_val(warmer, temp, X, X is temp + 1).
causes_val(cooler, temp, X, X is temp - 1).
causes_val(fan(S), fan, S, true).
causes_val(knock, knocked, yes, true).
causes_val(check_door, knocked, no, true).

senses(check_door, door).

poss(fan(on), fan = off).
poss(fan(off), fan = on).
poss(beep, true).
poss(check_door, true).

initially(temp, 0).
initially(fan, off).
initially(knocked, no).
initially(door, closed).

proc(hot, temp > 1).
proc(answer_door, [check_door, if(door = open, beep, [])]).

% Reacts for as long as something needs doing, then stops.
proc(busy_control, prioritized_interrupts(
        [ interrupt(and(hot, fan = off), fan(on)),
          interrupt(and(neg(hot), fan = on), fan(off)),
          interrupt(knocked = yes, answer_door) ])).

% Looks once; at night (`late`, set by the `night` entry point) beeps anyway.
proc(calm_control, [answer_door, if(late, beep, [])]).
