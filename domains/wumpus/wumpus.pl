/*  The Wumpus world (manual §7.1): indigologd's own agent, in the legacy
    syntax, for the possible-values projector (indigologd --projector know).

    The dungeon is an N×N grid of squares loc(X,Y) (X the column, Y the
    row, loc(1,1) the entrance, `up` is Y+1). N is the Size of the main
    file's wumpus_config/5, else 8. Somewhere are pits, one Wumpus and
    gold. The agent starts at loc(1,1) facing right and knows nothing else;
    at each new square it senses the stench (smell: the Wumpus is here or
    next door), the breeze (senseBreeze: a pit next door) and the glitter
    (senseGold: gold here); outcomes are 1 or 0. Its arrow (shootFwd) flies
    to the wall in the direction it faces; a dying Wumpus screams (the
    exogenous action `scream`).

    Fluents (possible values): locAgent, dirAgent (right, down, left, up),
    inDungeon, hasArrow, hasGold, aliveWumpus (true/false), locWumpus (any
    square but the entrance), isPit(L), isGold(L) (true/false),
    visited(L) (sensed there already).

    Controller 1 (safe; controller 2, main.pl's default, is risk-aware,
    see mainControl(2) and README.md), prioritized interrupts, highest first:
      1. the Wumpus is known to lie in one direction, alive, and the arrow
         is there: face it and shoot;
      2. gold is known here: pick it up;
      3. this square has not been sensed: senseGold, then smell and
         senseBreeze where they can tell something new;
      4. no gold yet: walk to the nearest safe unvisited square;
      5. no gold yet and the Wumpus is known to lie in line with some safe
         square: walk there (then 1 shoots);
      6. no gold yet, the arrow still there, and a square known pit-free
         but maybe the Wumpus's lies straight ahead in some direction:
         face it, shoot and smell (no scream: the Wumpus is not in that
         line; a scream: it is dead; either way the square is safe);
      7. the same from a safe square to walk to;
    when none of them can move, the interrupts stop and the agent walks
    back to loc(1,1) along one path planned once, and climbs out.
    It only ever steps onto squares it knows to be safe (no pit, no live
    Wumpus): moveFwd is possible only then. Paths are planned by
    breadth-first search (wumpus_path.pl) over the squares known safe,
    again at every step; the agent does the first action of the plan.
*/

:- dynamic controller/1.
:- discontiguous proc/2, causes/4, settles/5, rejects/5, poss/2.

:- ensure_loaded(wumpus_path).
:- use_module(wumpus_risk).

                 /* The grid */

gridSize(N) :-
    current_predicate(wumpus_config/5),
    wumpus_config(_, N, _, _, _),
    integer(N),
    !.
gridSize(8).

location(loc(X, Y)) :-
    gridSize(N),
    between(1, N, Y),
    between(1, N, X).

direction(D) :- member(D, [right, down, left, up]).

clockwise(right, down).
clockwise(down, left).
clockwise(left, up).
clockwise(up, right).

step(right, 1, 0).
step(down, 0, -1).
step(left, -1, 0).
step(up, 0, 1).

% ahead(+L, +D, -L1): L1 is the square next to L in direction D.
ahead(loc(X, Y), D, loc(X1, Y1)) :-
    step(D, DX, DY),
    X1 is X + DX,
    Y1 is Y + DY,
    gridSize(N),
    X1 >= 1, X1 =< N,
    Y1 >= 1, Y1 =< N.

adjacent(L, L1) :-
    direction(D),
    ahead(L, D, L1).

% near(L, L1): L1 is L or next to it (where a stench is felt).
near(L, L) :- location(L).
near(L, L1) :- adjacent(L, L1).

% inDir(+From, ?To, ?D): To lies straight ahead of From facing D (an
% unbound To is generated: conditions may ask for it, negated too).
inDir(From, To, D) :-
    ( ground(To) -> true ; location(To) ),
    in_dir(From, To, D).

in_dir(loc(X, Y), loc(X1, Y), right) :- X1 > X.
in_dir(loc(X, Y), loc(X1, Y), left) :- X1 < X.
in_dir(loc(X, Y), loc(X, Y1), up) :- Y1 > Y.
in_dir(loc(X, Y), loc(X, Y1), down) :- Y1 < Y.

                 /* Fluents */

fun_fluent(locAgent).
fun_fluent(dirAgent).
fun_fluent(inDungeon).
fun_fluent(hasArrow).
fun_fluent(hasGold).
fun_fluent(aliveWumpus).
fun_fluent(locWumpus).
fun_fluent(shotFrom).
fun_fluent(shotDir).
fun_fluent(isPit(L)) :- location(L).
fun_fluent(isGold(L)) :- location(L).
fun_fluent(visited(L)) :- location(L).
fun_fluent(breeze(L)) :- location(L).

initially(locAgent, loc(1, 1)).
initially(dirAgent, right).
initially(inDungeon, false).
initially(hasArrow, true).
initially(hasGold, false).
initially(aliveWumpus, true).
initially(shotFrom, none).
initially(shotDir, none).
initially(locWumpus, L) :- location(L), L \== loc(1, 1).
initially(isPit(L), V) :-
    location(L),
    ( L == loc(1, 1) -> V = false ; member(V, [false, true]) ).
initially(isGold(L), V) :- location(L), member(V, [false, true]).
initially(visited(L), false) :- location(L).
initially(breeze(L), V) :- location(L), member(V, [0, 1]).

cache(_) :- fail.

                 /* Actions */

prim_action(enter).
prim_action(moveFwd).
prim_action(riskFwd).
prim_action(turn).
prim_action(shootFwd).
prim_action(pickGold).
prim_action(climb).
prim_action(smell).
prim_action(senseBreeze).
prim_action(senseGold).
prim_action(A) :- exog_action(A).

exog_action(scream).

poss(enter, inDungeon = false).
poss(moveFwd, and(inDungeon = true, safe_forward)).
% riskFwd: the device's moveFwd onto a square not known safe (the
% risk-aware controller's gamble; wumpus_device_action/2).
poss(riskFwd, and(inDungeon = true, some(l, location, ahead(locAgent, dirAgent, l)))).
poss(turn, inDungeon = true).
poss(shootFwd, and(inDungeon = true, hasArrow = true)).
poss(pickGold, and(inDungeon = true, isGold(locAgent) = true)).
poss(climb, and(inDungeon = true, locAgent = loc(1, 1))).
poss(smell, inDungeon = true).
poss(senseBreeze, inDungeon = true).
poss(senseGold, inDungeon = true).
poss(A, true) :- exog_action(A).

causes(enter, inDungeon, true, true).
causes(climb, inDungeon, false, true).
causes(moveFwd, locAgent, L, ahead(locAgent, dirAgent, L)).
causes(riskFwd, locAgent, L, ahead(locAgent, dirAgent, L)).
causes(turn, dirAgent, D, clockwise(dirAgent, D)).
causes(shootFwd, hasArrow, false, true).
causes(shootFwd, shotFrom, L, locAgent = L).
causes(shootFwd, shotDir, D, dirAgent = D).
causes(scream, aliveWumpus, false, true).
causes(pickGold, hasGold, true, true).
causes(pickGold, isGold(L), false, locAgent = L).
causes(senseGold, visited(L), true, locAgent = L).

senses(smell).
senses(senseBreeze).
senses(senseGold).

% Glitter: gold here or not.
settles(senseGold, 1, isGold(L), true, locAgent = L).
settles(senseGold, 0, isGold(L), false, locAgent = L).
% Sensing at all: the agent is alive, so here is no pit and no live
% Wumpus (what a risky step that did not kill teaches).
settles(senseGold, _, isPit(L), false, locAgent = L).
rejects(senseGold, _, locWumpus, L, and(aliveWumpus = true, locAgent = L)).
% The breeze felt here, kept (the risk library counts the constraints).
settles(senseBreeze, 1, breeze(L), 1, locAgent = L).
settles(senseBreeze, 0, breeze(L), 0, locAgent = L).
% No breeze: no pit next door. A breeze with every neighbour but one known
% pit-free: a pit there.
settles(senseBreeze, 0, isPit(L), false, adjacent(locAgent, L)).
settles(senseBreeze, 1, isPit(L), true,
        and(adjacent(locAgent, L),
            all(l, location, or(neg(adjacent(locAgent, l)),
                                or(l = L, isPit(l) = false))))).
% No stench: the Wumpus is not here nor next door; a stench: it is.
rejects(smell, 0, locWumpus, L, near(locAgent, L)).
rejects(smell, 1, locWumpus, L, and(location(L), neg(near(locAgent, L)))).
% The arrow is gone and the Wumpus has not screamed: it is not in the
% arrow's line. (A scream travels before the outcome of the next action,
% so by the smell after the shot it is in the history; had it not been,
% the Wumpus is dead all the same.)
rejects(smell, _, locWumpus, L,
        and(hasArrow = false,
            and(aliveWumpus = true, and(location(L), inDir(shotFrom, L, shotDir))))).

                 /* Knowledge the programs use */

proc(safe(L), and(isPit(L) = false, or(aliveWumpus = false, neg(locWumpus = L)))).
proc(safe_forward, some(l, location, and(ahead(locAgent, dirAgent, l), safe(l)))).
proc(safe_squares(S), findall_known(l, and(location(l), safe(l)), S)).
proc(wumpus_square_open, some(l, location, and(locWumpus = l, isPit(l) = false))).
proc(wumpus_in_dir(D), and(aliveWumpus = true, inDir(locAgent, locWumpus, D))).

% The first action of a plan to the nearest safe unvisited square, to a
% safe square in line with the Wumpus, back to the entrance. Planned
% again at every step: an interrupt of higher priority (shooting) may
% have turned the agent meanwhile.
proc(explore_next(A),
     and(safe_squares(S),
         and(findall_known(l, and(location(l), and(visited(l) = false, safe(l))), T),
             apply(first_move, [plan_explore, locAgent, dirAgent, T, S, A])))).
proc(hunt_next(A),
     and(aliveWumpus = true,
         and(safe_squares(S),
             and(findall_known(l, and(location(l),
                                      and(safe(l), some(d, direction, inDir(l, locWumpus, d)))),
                               T),
                 apply(first_move, [plan_explore, locAgent, dirAgent, T, S, A]))))).
% Unsure: no pit, not visited, but maybe the Wumpus. An arrow shot along
% a line through it makes it safe: the Wumpus dies or is not there.
proc(unsure(L), and(isPit(L) = false, and(visited(L) = false, neg(know(safe(L)))))).
% The unsure squares are collected once (one findall_known over the
% grid); which lie in line with what is plain Prolog over that list.
proc(unsure_squares(U), findall_known(l, and(location(l), unsure(l)), U)).
proc(gamble_line(D),
     and(unsure_squares(U), apply(some_in_dir, [locAgent, U, D]))).
proc(gamble_next(A),
     and(unsure_squares(U),
         and(safe_squares(S),
             and(apply(squares_in_line, [S, U, T]),
                 apply(first_move, [plan_explore, locAgent, dirAgent, T, S, A]))))).
% The whole way home, planned once (the interrupts have stopped: nothing
% can change it).
proc(home_plan(P),
     and(safe_squares(S),
         apply(plan_path, [locAgent, dirAgent, [loc(1, 1)], S, P]))).

% The risk-aware controller's knowledge, gathered with findall_known, and
% its plan: walk to a safe square next to the frontier square worth the
% risk (wumpus_risk.pl), face it, shoot through it when that pays, else
% step onto it.
proc(risk_plan(P),
     and(findall_known(l, and(location(l), visited(l) = true), V),
         and(findall_known(l, and(location(l), breeze(l) = 1), B),
             and(findall_known(l, and(location(l), isPit(l) = false), F),
                 and(findall_known(l, and(location(l), isPit(l) = true), K),
                     and(findall_known(l, and(location(l), neg(know(neg(locWumpus = l)))), W),
                         and(safe_squares(S),
                             apply(risk_step_plan,
                                   [locAgent, dirAgent, hasArrow, aliveWumpus,
                                    V, B, F, K, W, S, P])))))))).

                 /* Programs */

proc(face(D), while(neg(dirAgent = D), turn)).
% Sense what is not known already, the glitter first: gold here (then
% picked up, the agent goes home) makes stench and breeze useless. No
% smell when the Wumpus is dead (where it lies no longer matters) or the
% stench here is known either way (every place left for it is next door,
% or none is); no breeze when every neighbour is known to be pit-free or
% one known to be a pit (the breeze would say nothing the risk library
% counts). The glitter is always sensed: it marks the square visited.
proc(sense_here, [senseGold,
                  if(or(gold_found, or(aliveWumpus = false, kwhether(wumpus_near))), [], smell),
                  if(or(gold_found, kwhether(pit_next)), [], senseBreeze)]).
proc(gold_found, or(hasGold = true, isGold(locAgent) = true)).
% (one atom over the possible values of locWumpus: cheaper than a
% quantifier over the grid)
proc(wumpus_near, near(locAgent, locWumpus)).
proc(pit_next, some(l, location, and(adjacent(locAgent, l), isPit(l) = true))).
proc(explore, pi(a, [?(explore_next(a)), a])).
proc(hunt, pi(a, [?(hunt_next(a)), a])).
proc(gamble_walk, pi(a, [?(gamble_next(a)), a])).
% The smell after a shot tells where the Wumpus is not (the arrow's
% line) when it did not scream; after a scream it says nothing.
proc(smell_if_alive, if(aliveWumpus = true, smell, [])).
proc(gamble_shot, pi(d, [?(gamble_line(d)), face(d), shootFwd, smell_if_alive])).
proc(go_home, pi(p, [?(home_plan(p)), p])).
proc(risk_step, pi(p, [?(risk_plan(p)), p])).

% The exploring interrupts: they stop (stop_interrupts) when none can
% move, then the agent goes home along one planned path and climbs out.
% Worth is the condition on which a located Wumpus is worth shooting
% (and hunting).
explore_interrupts(Worth,
    [ interrupt(d, and(inDungeon = true,
                       and(hasGold = false, and(hasArrow = true, and(Worth, wumpus_in_dir(d))))),
                [face(d), shootFwd]),
      interrupt(and(inDungeon = true, isGold(locAgent) = true), pickGold),
      interrupt(and(inDungeon = true, visited(locAgent) = false), sense_here),
      interrupt(and(inDungeon = true, hasGold = false), explore),
      interrupt(and(inDungeon = true, and(hasGold = false, and(hasArrow = true, Worth))), hunt),
      % (the test in the body: a condition must be decidable negated too)
      interrupt(and(inDungeon = true, and(hasGold = false, hasArrow = true)), gamble_shot),
      interrupt(and(inDungeon = true, and(hasGold = false, hasArrow = true)), gamble_walk)
    ]).

% Controller 1, safe: only ever onto squares known safe.
proc(mainControl(1), [enter, prioritized_interrupts(L), go_home, climb]) :-
    explore_interrupts(true, L).
% Controller 2, risk-aware: when nothing safe is left, a risky step when
% its expected value beats going home (wumpus_risk.pl). It shoots a
% located Wumpus only when that opens a square (known pit-free) to
% explore; otherwise the arrow is kept for the risky steps, where the
% risk library shoots when the risk it removes is worth the 10 points.
proc(mainControl(2), [enter, prioritized_interrupts(L), go_home, climb]) :-
    explore_interrupts(wumpus_square_open, L0),
    append(L0, [interrupt(and(inDungeon = true, hasGold = false), risk_step)], L).

% The controller: controller(N) (the daemon's --controller N, which
% asserts it with N an atom, or a main file's fact), 1 or safe, 2 or
% risk; else the main file's default_controller/1 (2 in main.pl and the
% batch script); else the safe one (what other main files loading this
% domain, such as tests/legacy/gen2002's, were written for).
:- dynamic default_controller/1.
proc(main, mainControl(N)) :- controller(C), controller_number(C, N), !.
proc(main, mainControl(N)) :- default_controller(C), controller_number(C, N), !.
proc(main, mainControl(1)).

controller_number(C, N) :- integer(C), !, N = C.
controller_number(safe, 1) :- !.
controller_number(risk, 2) :- !.
controller_number(C, N) :- atom(C), atom_number(C, N), integer(N).

%!  wumpus_device_action(+A, -DeviceAction) is semidet.
%
%   What the device is asked to do for the domain action A (riskFwd is
%   the device's moveFwd).
wumpus_device_action(riskFwd, moveFwd) :- !.
wumpus_device_action(A, A) :-
    prim_action(A),
    \+ exog_action(A).

% Helpers of the conditions (apply/2).

% some_in_dir(+From, +Squares, -D): some square of Squares lies straight
% ahead of From facing D.
% (Helpers called with inputs not yet bound fail: the projector may try
% a condition's parts in any order.)
some_in_dir(From, Squares, D) :-
    ground(From-Squares),
    direction(D),
    once(( member(X, Squares), in_dir(From, X, D) )).

% squares_in_line(+Safe, +Squares, -T): the squares of Safe with some
% square of Squares in line.
squares_in_line(Safe, Squares, T) :-
    ground(Safe-Squares),
    include([L]>>once(( member(X, Squares), in_dir(L, X, _) )), Safe, T).

% risk_step_plan(+Loc, +Dir, +HasArrow, +Alive, +Visited, +Breezy,
% +PitFree, +Pits, +WumpusCands, +Safe, -Plan): the actions of the risky
% step worth taking, if any (wumpus_risk:risk_choice/4).
risk_step_plan(Loc, Dir, HasArrow, Alive, V, B, F, K, W, Safe, Plan) :-
    ground(t(Loc, Dir, HasArrow, Alive, V, B, F, K, W, Safe)),
    gridSize(N),
    pit_prior(P),
    risk_choices(k(N, P, V, B, F, K, W, Alive), HasArrow, Choices, Pd),
    findall(Len-Plan0,
            ( member(step(X, Shoot), Choices),
              step_plan(Loc, Dir, Safe, X, Shoot, Plan0),
              length(Plan0, Len) ),
            Plans),
    keysort(Plans, [_-Plan|_]),     % of the least risky, the nearest
    (   getenv('WUMPUS_RISK_DEBUG', _)
    ->  frontier_risks(k(N, P, V, B, F, K, W, Alive), Rs, _),
        format(user_error, "risk: at ~w plan ~w pd=~3f~n  breezy=~w~n  pits=~w~n  wumpus=~w~n  risks=~w~n",
               [Loc, Plan, Pd, B, K, W, Rs])
    ;   true
    ).

% step_plan(+Loc, +Dir, +Safe, +X, +Shoot, -Plan): walk to a safe square
% next to X, face X, shoot through it or step onto it.
step_plan(Loc, Dir, Safe, X, Shoot, Plan) :-
    findall(A-D, ( member(A, Safe), direction(D), ahead(A, D, X) ), Sides),
    pairs_keys(Sides, Starts),
    plan_path(Loc, Dir, Starts, Safe, Path),
    walk(Path, Loc, Dir, End, EndDir),
    memberchk(End-D, Sides),
    turns(EndDir, D, Turns),
    (   Shoot == true -> Last = [shootFwd, smell_if_alive] ; Last = [riskFwd] ),
    append([Path, Turns, Last], Plan).

walk([], L, D, L, D).
walk([moveFwd|As], L, D, L2, D2) :- ahead(L, D, L1), walk(As, L1, D, L2, D2).
walk([turn|As], L, D, L2, D2) :- clockwise(D, D1), walk(As, L, D1, L2, D2).

turns(D, D, []) :- !.
turns(D0, D, [turn|Ts]) :- clockwise(D0, D1), turns(D1, D, Ts).

pit_prior(P) :-
    current_predicate(wumpus_config/5),
    wumpus_config(_, _, PPits, _, _),
    number(PPits), PPits > 0, PPits < 100,
    !,
    P is PPits / 100.
pit_prior(0.1).
