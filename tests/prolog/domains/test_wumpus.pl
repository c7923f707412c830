/*  The Wumpus agent (domains/wumpus/wumpus.pl) offline on fixed worlds,
    with the Prolog world of wumpus_sim.pl: it gets gold it can reach
    safely and climbs out alive; it climbs out without dying when it
    cannot; it shoots a Wumpus it has located; it never steps onto a
    square it does not know to be safe.
*/
:- use_module(library(plunit)).
:- use_module(wumpus_sim).
:- ensure_loaded('../../../domains/wumpus/wumpus').

% The safe controller (main.pl's default is the risk-aware one,
% test_wumpus_risk_agent.pl).
:- retractall(controller(_)), assertz(controller(1)).

count(X, L, N) :- aggregate_all(count, member(X, L), N).

% random_world(+Seed, +Size, -World): pits with probability 0.15, the
% Wumpus and one gold on squares that are neither the entrance nor pits.
random_world(Seed, Size, world(Size, W, Pits, [G])) :-
    set_random(seed(Seed)),
    findall(loc(X, Y), ( between(1, Size, Y), between(1, Size, X), loc(X, Y) \== loc(1, 1) ), Squares),
    partition([_]>>(random(R), R < 0.15), Squares, Pits, Free),
    random_member(W, Free),
    random_member(G, Free).

% The world of the textbook (Russell & Norvig, fig. 7.2): gold at (2,3).
textbook(world(4, loc(1, 3), [loc(3, 1), loc(3, 3), loc(4, 4)], [loc(2, 3)])).

:- begin_tests(wumpus_agent).

test(empty_world_gold_next_door, [true(R == result(final, [enter, senseGold, smell, senseBreeze, moveFwd, senseGold, pickGold, turn, turn, moveFwd, climb], 1, true, true))]) :-
    play(world(4, loc(4, 4), [], [loc(2, 1)]), 200, R).
test(gold_reachable_safely) :-
    play(world(4, loc(4, 1), [loc(3, 3)], [loc(2, 3)]), 400, result(final, A, 1, true, true)),
    last(A, climb),
    memberchk(pickGold, A).
test(textbook_world_gold_and_out) :-
    textbook(W),
    play(W, 600, result(final, A, 1, true, true)),
    last(A, climb).
test(breeze_at_start_climbs_out, [true(A == [enter, senseGold, smell, senseBreeze, climb])]) :-
    % pits at (2,1) and (1,2): nothing is known safe; leave at once
    play(world(4, loc(4, 4), [loc(2, 1), loc(1, 2)], [loc(3, 3)]), 200, result(final, A, 0, true, true)).
test(gold_walled_in_by_pits_climbs_out) :-
    play(world(4, loc(1, 4), [loc(3, 1), loc(3, 2), loc(2, 3), loc(3, 4)], [loc(4, 1)]), 600,
         result(final, A, 0, true, true)),
    last(A, climb),
    \+ memberchk(pickGold, A).
test(shoots_the_located_wumpus) :-
    % no stench at (1,1) nor (1,2), one at (2,1): the Wumpus is at (3,1),
    % on the gold; it must be shot before the gold can be taken
    play(world(4, loc(3, 1), [loc(2, 3), loc(3, 2)], [loc(3, 1)]), 600,
         result(final, A, 1, true, true)),
    count(shootFwd, A, 1),
    once(nth1(S, A, shootFwd)),
    once(nth1(P, A, pickGold)),
    S < P,
    last(A, climb).
test(stench_at_start_shoot_to_learn_hit) :-
    % a stench at (1,1): the Wumpus is at (2,1) or (1,2); shooting right
    % kills it (a scream) and both squares are safe
    play(world(4, loc(2, 1), [], [loc(3, 3)]), 600, result(final, A, 1, true, true)),
    A = [enter, senseGold, smell, senseBreeze, shootFwd, moveFwd|_],
    count(shootFwd, A, 1).
test(stench_at_start_shoot_to_learn_miss) :-
    % the same with the Wumpus at (1,2): no scream, so it is not in row 1
    play(world(4, loc(1, 2), [], [loc(3, 3)]), 600, result(final, A, 1, true, true)),
    A = [enter, senseGold, smell, senseBreeze, shootFwd, smell, moveFwd|_],
    count(shootFwd, A, 1).
test(senses_only_what_is_unknown) :-
    % after the scream no more smells (a dead Wumpus is no danger); where
    % every neighbour is known pit-free no breeze is sensed (no pits here:
    % the squares inside the explored region have all their neighbours
    % known by then); the glitter everywhere
    play(world(4, loc(2, 1), [], [loc(3, 3)]), 600, result(final, A, 1, true, true)),
    A = [enter, senseGold, smell, senseBreeze, shootFwd, moveFwd, senseGold, senseBreeze|_],
    count(smell, A, 1),
    count(senseBreeze, A, NB),
    count(senseGold, A, NG),
    NB < NG.
test(eight_by_eight) :-
    play(world(8, loc(5, 5), [loc(3, 2), loc(6, 7), loc(2, 6)], [loc(7, 3)]), 2000,
         result(final, A, 1, true, true)),
    last(A, climb).

test(never_dies_in_random_worlds) :-
    forall(between(1, 15, Seed),
           (   random_world(Seed, 6, W),
               play(W, 3000, result(End, A, _, Alive, Climbed)),
               (   End == final, Alive == true, Climbed == true, last(A, climb)
               ->  true
               ;   format(user_error, "seed ~w: ~q ~q~n", [Seed, W, result(End, Alive, Climbed)]),
                   fail
               )
           )).

:- end_tests(wumpus_agent).
