/*  digger: a FLUX agent for a small Wumpus world (written for
    indigologd's tests). It walks to the first unvisited neighbour it
    knows is safe, north before east, senses there, grabs the gold when it
    glitters, and then goes home by the shortest path over the squares it
    visited (FLUX's planner) and climbs out. Directions are atoms: the
    state mixes integer and atom arguments.
*/
:- dynamic size/1.
size(4).

elementary_action(enter).
elementary_action(forward).
elementary_action(step).
elementary_action(turn).
elementary_action(grab).
elementary_action(climb).
compound_action(walk(_, _)).

clockwise(north, east).
clockwise(east, south).
clockwise(south, west).
clockwise(west, north).

offset(north, 0, 1).
offset(east, 1, 0).
offset(south, 0, -1).
offset(west, -1, 0).

next_square(X, Y, D, X1, Y1) :-
    offset(D, DX, DY),
    size(N),
    [X1, Y1] :: 1..N,
    X1 #= X + DX,
    Y1 #= Y + DY.

start(Z) :-
    size(N),
    Z = [wumpus(WX, WY)|Z1],
    [WX, WY] :: [1..N],
    (WX #\= 1) #\/ (WY #\= 1),
    not_holds_all(wumpus(_, _), Z1),
    not_holds(pit(1, 1), Z1),
    not_holds_all(at(_, _), Z1),
    not_holds_all(facing(_), Z1),
    not_holds_all(has(_), Z1),
    M is N + 1,
    not_holds_all(pit(0, _), Z1), not_holds_all(pit(M, _), Z1),
    not_holds_all(pit(_, 0), Z1), not_holds_all(pit(_, M), Z1),
    duplicate_free(Z).

state_update(Z1, enter, Z2, Percepts) :-
    update(Z1, [at(1, 1), facing(east)], [], Z2),
    perceive(1, 1, Percepts, Z2).
state_update(Z1, forward, Z2, Percepts) :-
    moved(Z1, Z2, X, Y),
    perceive(X, Y, Percepts, Z2).
state_update(Z1, step, Z2, []) :-
    moved(Z1, Z2, _, _).
state_update(Z1, turn, Z2, []) :-
    holds(facing(D), Z1),
    clockwise(D, D1),
    update(Z1, [facing(D1)], [facing(D)], Z2).
state_update(Z1, grab, Z2, []) :-
    holds(at(X, Y), Z1),
    update(Z1, [has(gold)], [gold(X, Y)], Z2).
state_update(Z1, climb, Z2, []) :-
    holds(facing(D), Z1),
    update(Z1, [], [at(1, 1), facing(D)], Z2).
state_update(Z1, walk(X, Y), Z2, []) :-
    holds(at(X0, Y0), Z1),
    update(Z1, [at(X, Y)], [at(X0, Y0)], Z2).

moved(Z1, Z2, X1, Y1) :-
    holds(at(X, Y), Z1),
    holds(facing(D), Z1),
    next_square(X, Y, D, X1, Y1),
    update(Z1, [at(X1, Y1)], [at(X, Y)], Z2).

perceive(X, Y, [Breeze, Stench, Glitter], Z) :-
    around(X, Y, pit, Breeze, Z),
    around(X, Y, wumpus, Stench, Z),
    (   Glitter == true -> holds(gold(X, Y), Z) ; not_holds(gold(X, Y), Z) ).

around(X, Y, Kind, Felt, Z) :-
    XE #= X + 1, XW #= X - 1, YN #= Y + 1, YS #= Y - 1,
    Fs = [F1, F2, F3, F4],
    F1 =.. [Kind, XE, Y], F2 =.. [Kind, X, YN],
    F3 =.. [Kind, XW, Y], F4 =.. [Kind, X, YS],
    (   Felt == true
    ->  or(Fs, Z)
    ;   not_all(Fs, Z)
    ).

not_all([], _).
not_all([F|Fs], Z) :- not_holds(F, Z), not_all(Fs, Z).

safe(X, Y, Z) :-
    knows_not(pit(X, Y), Z),
    knows_not(wumpus(X, Y), Z).

dig :-
    start(Z0),
    execute(enter, Z0, Z1),
    explore([[1, 1]], Z1).

explore(Visited, Z) :-
    knows_val([X, Y], at(X, Y), Z),
    (   knows(gold(X, Y), Z)
    ->  execute(grab, Z, Z1),
        go_home(Visited, Z1)
    ;   member(D, [north, east]),
        next_square(X, Y, D, X1, Y1),
        \+ member([X1, Y1], Visited),
        safe(X1, Y1, Z)
    ->  face(D, Z, Z1),
        execute(forward, Z1, Z2),
        explore([[X1, Y1]|Visited], Z2)
    ;   go_home(Visited, Z)
    ).

face(D, Z1, Z2) :-
    (   knows(facing(D), Z1)
    ->  Z2 = Z1
    ;   execute(turn, Z1, Z),
        face(D, Z, Z2)
    ).

go_home(Visited, Z) :-
    (   knows(at(1, 1), Z)
    ->  Z1 = Z
    ;   plan(home(Visited, []), Plan, Z),
        execute(Plan, Z, Z1)
    ),
    execute(climb, Z1, _).

% Planning: walk over visited squares, never twice on one, until home.
plan_proc(home(Visited, Been), (?(at_home) # [?(walkable(X, Y, Visited, Been, Been1)), walk(X, Y), home(Visited, Been1)])).

at_home(S, Z) :- knows(at(1, 1), S, Z).

walkable(X1, Y1, Visited, Been, [[X, Y]|Been], S, Z) :-
    knows_val([X, Y], at(X, Y), S, Z),
    member(D, [north, east, south, west]),
    next_square(X, Y, D, X1, Y1),
    member([X1, Y1], Visited),
    \+ member([X1, Y1], Been).

plan_cost(home(_, _), Plan, Cost) :-
    length(Plan, Cost).

execute_compound_action(walk(X, Y), Z1, Z2) :-
    holds(at(X0, Y0), Z1),
    member(D, [north, east, south, west]),
    next_square(X0, Y0, D, X, Y),
    !,
    face(D, Z1, Z),
    execute(step, Z, Z2).
