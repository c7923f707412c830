/*  A small legacy-style domain (module user) for the transition-system
    tests: a counter n, a location, a door.
*/

loc(home).
loc(shop).
loc(park).
locs([home, shop, park]).

prim_fluent(n).
fun_fluent(at).
fun_fluent(target).
rel_fluent(door_open).

prim_action(a).
prim_action(b).
prim_action(c).
prim_action(inc).
prim_action(dec).
prim_action(blocked).
prim_action(open_door).
prim_action(peek).
prim_action(go(X)) :- loc(X).
prim_action(A) :- exog_action(A).
prim_action(step(N)) :- integer(N).   % guarded on its argument
% A declaration in which the cycle's interrupt falls (test_unknown).
prim_action(alarm(N)) :-
    (   nb_current(toy_interrupt_in_declaration, true)
    ->  throw(indigologd_interrupt(0))
    ;   integer(N)
    ).

exog_action(bump).
exog_action(halt).
exog_action(abort).

poss(step(_), true).
poss(alarm(_), true).
poss(a, true).
poss(b, true).
poss(c, true).
poss(inc, true).
poss(dec, n > 0).
poss(blocked, false).
poss(open_door, neg(door_open)).
poss(peek, true).
poss(go(X), neg(at = X)).
poss(A, true) :- exog_action(A).

causes_val(inc, n, V, V is n + 1).
causes_val(dec, n, V, V is n - 1).
causes_val(bump, n, V, V is n + 10).
causes_val(go(X), at, X, true).
causes_true(open_door, door_open, true).

senses(peek, door_open).

initially(n, 0).
initially(at, home).
initially(target, shop).
initially(door_open, false).

proc(twice(E), [E, E]).
proc(big, n > 2).
proc(count_to(K), while(n < K, inc)).
