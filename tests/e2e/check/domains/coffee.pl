/*  A small coffee-delivery domain (indigologd's own, written for the
    diagnosis tests): a robot takes coffee from the kitchen to people.
    Every mistake file next to it breaks this domain in one way.
*/
:- discontiguous proc/2, poss/2, prim_action/1, fun_fluent/1, initially/2, causes_true/3.

person(ann).
person(bob).
place(kitchen).
place(office(P)) :- person(P).

fun_fluent(loc).
rel_fluent(holding).
rel_fluent(served(P)) :- person(P).

initially(loc, kitchen).
initially(holding, false).
initially(served(P), false) :- person(P).

prim_action(go(L)) :- place(L).
poss(go(L), neg(loc = L)).
prim_action(pick).
poss(pick, and(loc = kitchen, neg(holding))).
prim_action(give(P)) :- person(P).
poss(give(P), and(holding, loc = office(P))).
prim_action(check_pot).
senses(check_pot, pot).
fun_fluent(pot).
initially(pot, unknown).
poss(check_pot, loc = kitchen).

exog_action(request(P)) :- person(P).
prim_action(A) :- exog_action(A).
poss(A, true) :- exog_action(A).

causes_val(go(L), loc, L, true).
causes_true(pick, holding, true).
causes_false(give(_), holding, true).
causes_true(give(P), served(P), true).

proc(deliver(P), [go(kitchen), pick, go(office(P)), give(P)]).
proc(control(one), [pick, go(office(ann)), give(ann)]).
proc(control(all), [deliver_first(ann), ?(holding = false)]).
proc(control(sense), [check_pot, check_pot, if(pot = full, [pick, go(office(ann)), give(ann)], [])]).
proc(deliver_first(P), [pick, go(office(P)), give(P)]).
proc(main, [pick, go(office(ann)), give(ann), ?(served(ann))]).
