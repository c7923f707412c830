:- module(wumpus_sim, [ play/3 ]).
/** <module> A Wumpus world in Prolog, and the cycle around it, for tests

The agent of domains/wumpus/wumpus.pl played offline: a stand-in for the
C++ cycle (roll when must_roll/1 says so, exogenous events at the front,
final before trans, commit to the first step) and for the device (a fixed
world that executes the agent's actions and answers its sensing).
*/

:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').

%!  play(+World, +Max, -Result) is det.
%
%   Run the agent's main program in World, a term
%   world(Size, Wumpus, Pits, Golds) (squares loc(X,Y)), for at most Max
%   steps. Result is result(End, Actions, Golds, Alive, Climbed): End is
%   `final`, `failed` or `limit`, Actions the domain actions done (oldest
%   first), Golds the gold picked, Alive and Climbed true/false.
play(world(Size, Wumpus, Pits, Golds), Max, result(End, Actions, Got, Alive, Climbed)) :-
    retractall(user:wumpus_config(_, _, _, _, _)),
    assertz(user:wumpus_config(test, Size, 0, 1, fixed)),
    set_projector(know),
    initializeDB,
    user:proc(main, E),
    S0 = s(Size, Wumpus, true, Pits, Golds, loc(1, 1), right, false, true, 0, true, false),
    loop(E, [], 0, Max, S0, [], Rev, End, S),
    reverse(Rev, Actions),
    S = s(_, _, _, _, _, _, _, _, _, Got, Alive, Climbed).

loop(_, _, N, Max, S, Rev, Rev, limit, S) :-
    N >= Max,
    !.
loop(E, H0, N, Max, S0, Rev0, Rev, End, S) :-
    (   must_roll(H0) -> roll_db(H0, H1) ; H1 = H0 ),
    take_exog(S0, S1, Exog),
    append(Exog, H1, H),
    N1 is N + 1,
    (   final(E, H)
    ->  Rev = Rev0, End = final, S = S1
    ;   trans(E, H, E1, H2)
    ->  after_step(E1, H, H2, N1, Max, S1, Rev0, Rev, End, S)
    ;   Rev = Rev0, End = failed, S = S1
    ).

after_step(E, H, H, N, Max, S0, Rev0, Rev, End, S) :-
    !,
    loop(E, H, N, Max, S0, Rev0, Rev, End, S).
after_step(E, _, [A|H], N, Max, S0, Rev0, Rev, End, S) :-
    system_action(A),
    !,
    (   A == abort_exec
    ->  Rev = Rev0, End = failed, S = S0
    ;   loop(E, [A|H], N, Max, S0, Rev0, Rev, End, S)
    ).
after_step(E, _, [A|H], N, Max, S0, Rev0, Rev, End, S) :-
    execute(A, S0, S1, Outcome),
    (   Outcome == failed
    ->  H1 = [abort, failed(A), A|H]
    ;   sensing(A, _)
    ->  handle_sensing(A, [A|H], Outcome, H1)
    ;   H1 = [A|H]
    ),
    loop(E, H1, N, Max, S1, [A|Rev0], Rev, End, S).

% The scream, once, after the arrow killed the Wumpus.
take_exog(s(Z, W, scream, P, G, L, D, I, Ar, Got, Al, C),
          s(Z, W, false, P, G, L, D, I, Ar, Got, Al, C), [scream]) :- !.
take_exog(S, S, []).

% execute(+A, +S0, -S, -Outcome): the world does A.
execute(_, S, S, failed) :-
    arg(11, S, false),
    !.
execute(enter, s(Z, W, Wa, P, G, _, _, _, Ar, Got, Al, _),
        s(Z, W, Wa, P, G, loc(1, 1), right, true, Ar, Got, Al, false), ok) :- !.
execute(_, S, S, failed) :-
    arg(8, S, false),
    !.
execute(riskFwd, S0, S, Out) :-
    !,
    execute(moveFwd, S0, S, Out).
execute(turn, s(Z, W, Wa, P, G, L, D, I, Ar, Got, Al, C),
        s(Z, W, Wa, P, G, L, D1, I, Ar, Got, Al, C), ok) :-
    !,
    user:clockwise(D, D1).
execute(moveFwd, s(Z, W, Wa, P, G, L, D, I, Ar, Got, _, C),
        s(Z, W, Wa, P, G, L1, D, I, Ar, Got, Al, C), Out) :-
    !,
    (   user:ahead(L, D, L1) -> true ; L1 = L ),
    (   ( memberchk(L1, P) ; L1 == W, Wa == true )
    ->  Al = false, Out = failed
    ;   Al = true, Out = ok
    ).
execute(shootFwd, s(Z, W, Wa, P, G, L, D, I, true, Got, Al, C),
        s(Z, W, Wa1, P, G, L, D, I, false, Got, Al, C), ok) :-
    !,
    (   Wa == true, user:inDir(L, W, D) -> Wa1 = scream ; Wa1 = Wa ).
execute(shootFwd, S, S, ok) :- !.
execute(pickGold, s(Z, W, Wa, P, G, L, D, I, Ar, Got, Al, C),
        s(Z, W, Wa, P, G1, L, D, I, Ar, Got1, Al, C), Out) :-
    !,
    (   selectchk(L, G, G1) -> Got1 is Got + 1, Out = ok ; G1 = G, Got1 = Got, Out = failed ).
execute(climb, s(Z, W, Wa, P, G, L, D, _, Ar, Got, Al, _),
        s(Z, W, Wa, P, G, L, D, false, Ar, Got, Al, true), ok) :-
    L == loc(1, 1),
    !.
execute(climb, S, S, failed) :- !.
execute(smell, S, S, Out) :-
    !,
    S = s(_, W, _, _, _, L, _, _, _, _, _, _),
    ( user:near(L, W) -> Out = 1 ; Out = 0 ).
execute(senseBreeze, S, S, Out) :-
    !,
    S = s(_, _, _, P, _, L, _, _, _, _, _, _),
    ( user:adjacent(L, L1), memberchk(L1, P) -> Out = 1 ; Out = 0 ).
execute(senseGold, S, S, Out) :-
    !,
    S = s(_, _, _, _, G, L, _, _, _, _, _, _),
    ( memberchk(L, G) -> Out = 1 ; Out = 0 ).
execute(_, S, S, ok).
