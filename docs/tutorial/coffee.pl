/*  The coffee robot of the tutorial (docs/tutorial.md).

    The robot starts in the kitchen, where a coffee pot may be full or
    empty: it does not know which until it looks (check_pot, a sensing
    action). People in three offices order coffee (order(N), an exogenous
    action). Controllers, chosen with --controller N:
      1  serve office 2 once: look at the pot, brew if it is empty
      2  a service: wait for orders, serve each one, go back to the kitchen
      3  search: get to office 3 by looking ahead
*/
:- dynamic controller/1.

office(N) :- between(1, 3, N).
place(kitchen).
place(office(N)) :- office(N).

fun_fluent(loc).                 % where the robot is
fun_fluent(pot).                 % full or empty, learnt by check_pot
rel_fluent(holding).             % a cup of coffee in the robot's hand
rel_fluent(wants(N)) :- office(N).

prim_action(go(P)) :- place(P).
prim_action(check_pot).
prim_action(brew).
prim_action(fill).
prim_action(give(N)) :- office(N).
prim_action(A) :- exog_action(A).
exog_action(order(N)) :- office(N).

poss(go(P), neg(loc = P)).
poss(check_pot, loc = kitchen).
poss(brew, and(loc = kitchen, pot = empty)).
poss(fill, and(loc = kitchen, and(pot = full, neg(holding)))).
poss(give(N), and(loc = office(N), holding)).
poss(A, true) :- exog_action(A).

causes_val(go(P), loc, P, true).
causes_val(brew, pot, full, true).
causes_true(fill, holding, true).
causes_true(order(N), wants(N), true).
causes_false(give(_), holding, true).
causes_false(give(N), wants(N), true).

senses(check_pot, pot).

initially(loc, kitchen).
initially(pot, unknown).
initially(holding, false).
initially(wants(N), false) :- office(N).

cache(_) :- fail.

proc(goto(P), if(loc = P, [], go(P))).
proc(coffee, [goto(kitchen), check_pot, if(pot = empty, brew), fill]).
proc(serve(N), [coffee, go(office(N)), give(N)]).

proc(mainControl(1), serve(2)).
proc(mainControl(2), prioritized_interrupts([
        interrupt(n, wants(n), serve(n)),
        interrupt(neg(loc = kitchen), go(kitchen)),
        interrupt(true, wait) ])).
proc(mainControl(3), search([pi(p, place, go(p)), ?(loc = office(3))])).

proc(main, mainControl(N)) :- controller(N), !.
proc(main, mainControl(1)).
