% A legacy-style application that defines a predicate the legacy system's
% tools gave it, as the 2015 Wumpus-FLUX main_ecl.pl defines type_prolog/1:
% its own definition wins (it says ecl), started from the saved state as
% from the sources.
type_prolog(ecl).

prim_action(say(_)).
poss(say(_), true).

proc(main, if(type_prolog(ecl), say(ecl), say(swi))).
