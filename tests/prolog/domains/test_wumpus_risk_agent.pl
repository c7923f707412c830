/*  The risk-aware Wumpus controller (controller 2 of
    domains/wumpus/wumpus.pl) offline on fixed worlds, with the Prolog
    world of wumpus_sim.pl: it steps onto a frontier square when the risk
    is worth it and gets gold the safe controller cannot reach; it goes
    home when the risk is too high; it shoots before stepping where the
    Wumpus may be.
*/
:- use_module(library(plunit)).
:- use_module(wumpus_sim).
:- ensure_loaded('../../../domains/wumpus/wumpus').

count(X, L, N) :- aggregate_all(count, member(X, L), N).

with_controller(N, Goal) :-
    setup_call_cleanup(( retractall(user:controller(_)), assertz(user:controller(N)) ),
                       Goal,
                       retractall(user:controller(_))).

% Pits at (3,1) and (2,3): from the safe squares (1,1), (2,1), (1,2),
% (2,2), (1,3) nothing else is known safe; (3,2) and (1,4) have a pit with
% probability 0.17 each, (2,3) 0.92. The gold is at (4,4).
gamble_world(world(4, loc(4, 1), [loc(3, 1), loc(2, 3)], [loc(4, 4)])).

:- begin_tests(wumpus_risk_agent).

test(safe_controller_cannot_reach_the_gold) :-
    gamble_world(W),
    with_controller(1, play(W, 2000, result(final, A, 0, true, true))),
    \+ memberchk(riskFwd, A).

test(risky_step_gets_the_gold) :-
    gamble_world(W),
    with_controller(2, play(W, 2000, result(final, A, 1, true, true))),
    memberchk(riskFwd, A),
    last(A, climb).

test(breeze_at_start_climbs_out, [true(A == [enter, senseGold, smell, senseBreeze, climb])]) :-
    % a pit at (2,1) or (1,2) with probability 0.53: going home pays
    with_controller(2, play(world(4, loc(4, 4), [loc(2, 1), loc(1, 2)], [loc(3, 3)]), 200,
                            result(final, A, 0, true, true))).

test(shoots_before_stepping_where_the_wumpus_may_be) :-
    % a stench at (1,1), no breeze: the Wumpus at (2,1) or (1,2); the arrow
    % through one of them makes it safe
    with_controller(2, play(world(4, loc(1, 2), [], [loc(3, 3)]), 600,
                            result(final, A, 1, true, true))),
    count(shootFwd, A, 1),
    last(A, climb).

test(never_dies_where_safe_suffices) :-
    with_controller(2, play(world(4, loc(4, 4), [], [loc(2, 1)]), 200, result(final, A, 1, true, true))),
    \+ memberchk(riskFwd, A).

:- end_tests(wumpus_risk_agent).
