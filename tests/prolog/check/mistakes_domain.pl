/*  A coffee domain with one mistake of each kind, made on purpose, for
    tests/prolog/check (app_check.pl and why_failed.pl).
*/
:- discontiguous proc/2, poss/2, prim_action/1, fun_fluent/1.

person(ann).
person(bob).
place(kitchen).
place(office(P)) :- person(P).

fun_fluent(loc).
rel_fluent(holding).
fun_fluent(pot).                          % mistake: no initially/2
initially(loc, kitchen).
initially(holding, false).

prim_action(go(L)) :- place(L).
poss(go(L), neg(loc = L)).
prim_action(pick).
poss(pick, and(loc = kitchen, neg(holding))).
prim_action(give(P)) :- person(P).
poss(give(P), and(holding, loc = office(P))).
prim_action(brew).                        % mistake: no poss/2
poss(grind, true).                        % mistake: no prim_action/1
prim_action(pour).
pos(pour, true).                          % mistake: pos for poss

exog_action(request(P)) :- person(P).

causes_val(go(L), loc, L, true).
causes_true(pick, holding, true).
causes_false(give(_), holding, true).

proc(typo, [pick, giv(ann)]).             % mistake: giv for give
proc(undefined_fluent, [?(delivered(ann) = true)]).  % mistake: no such fluent
proc(false_test, [?(loc = office(bob))]).
proc(false_poss, [give(ann)]).
proc(not_executable, [request(ann)]).
proc(loop, interrupt(holding, give(ann))).
proc(deliver(P), [pick, go(office(P)), give(P)]).
proc(nested, [deliver(ann), give(bob)]).
proc(wrong_argument, [go(garage)]).
proc(control(one), [pick]).
proc(mainControl(2), [pick]).
proc(bound_names, pi(p, [?(p = ann), give(p)])).

% A sensing action, for the --sensing script tests.
prim_action(check_pot).
poss(check_pot, true).
senses(check_pot, pot).
