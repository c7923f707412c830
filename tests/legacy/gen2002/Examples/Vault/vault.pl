/*  The vault: a robot on a 3x3 grid of rooms X#Y, starting at 1#1, looks
    for the gold, which may be in room 3#1, 1#3 or 3#3 (it does not know
    which). Looking (sensing action look: 1 gold here, 0 none) settles or
    rejects where the gold is; the robot walks along the paths lib/alpha_star
    finds. Possible-values axioms (eval_know). Written for indigologd's tests.

    mainControl(1): visit the rooms the gold may still be in, in order,
    until it is known where it is; pick it up and bring it home.
*/

:- ['../../lib/alpha_star'].

:- dynamic controller/1.

room(X#Y) :- between(1, 3, X), between(1, 3, Y).

fun_fluent(at).
fun_fluent(gold).
fun_fluent(carrying).

initially(at, 1#1).
initially(gold, 3#1).
initially(gold, 1#3).
initially(gold, 3#3).
initially(carrying, no).

prim_action(move(D)) :- member(D, [east, north, west, south]).
prim_action(look).
prim_action(pick).

senses(look).

poss(move(D), apply(next_room, [at, D, _])).
poss(look, true).
poss(pick, know(gold = at)).

next_room(X#Y, east, X1#Y) :- X < 3, X1 is X + 1.
next_room(X#Y, north, X#Y1) :- Y < 3, Y1 is Y + 1.
next_room(X#Y, west, X1#Y) :- X > 1, X1 is X - 1.
next_room(X#Y, south, X#Y1) :- Y > 1, Y1 is Y - 1.

causes(move(D), at, R1, next_room(at, D, R1)).
causes(pick, carrying, yes, true).

settles(look, 1, gold, R, at = R).
rejects(look, 0, gold, R, at = R).

cache(_) :- fail.

% For lib/alpha_star.
pathfind_move(R, R1, move(D)) :- next_room(R, D, R1).
pathfind_heuristic(X#Y, X1#Y1, H) :- H is abs(X - X1) + abs(Y - Y1).

proc(go_to(R), pi(path, [?(pathfind(at, R, path)), for(m, path, m)])).

proc(gold_may_be(R), neg(know(neg(gold = R)))).
proc(gold_known, some(r, room, know(gold = r))).

proc(mainControl(1),
     [ for(r, [3#1, 1#3, 3#3],
           if(and(neg(gold_known), gold_may_be(r)), [go_to(r), look])),
       pi(r, room, [?(know(gold = r)), go_to(r)]),
       pick,
       go_to(1#1) ]).

proc(main, mainControl(N)) :- controller(N), !.
