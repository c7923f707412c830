/*  A tiny Wumpus agent in the 2002-2015 syntax (evalbat), written for
    indigologd's tests of the legacy Wumpus device rules: like the old
    KBAT domain it never does `enter` (the robot starts inside at (1,1)
    facing right), and it learns that the Wumpus died only from the
    exogenous `scream`.

    mainControl(1): smell, shoot ahead; if the Wumpus screamed walk two
    squares ahead (onto its square) and climb; else walk ahead once and
    climb. `scream` must be in the history before the `if` is decided.
*/
:- dynamic controller/1.

prim_fluent(stench).
prim_fluent(wumpus).

prim_action(smell).
prim_action(shootFwd).
prim_action(moveFwd).
prim_action(climb).
exog_action(scream).
prim_action(A) :- exog_action(A).

poss(_, true).

causes_val(scream, wumpus, dead, true).
senses(smell, stench).

cache(_) :- fail.

initially(wumpus, alive).
initially(stench, unknown).

proc(mainControl(1),
     [ smell, shootFwd,
       if(wumpus = dead, [moveFwd, moveFwd, climb], [moveFwd, climb]) ]).
