/*  plunit tests for pathfind/6 of prolog/legacy/lib/alpha_star.pl: the
    typed planner CLIMA's agent calls (pathfind(L1, L2, safe(N), Limit,
    Plan, Stats)), with the application's pathfind_move/4 and
    pathfind_f_function/8 in user.
*/
:- use_module(library(plunit)).
:- use_module('../../../prolog/legacy/lib/alpha_star').

% A 4x3 grid of loc(X,Y); loc(2,1) and loc(2,2) may be unsafe.
:- dynamic user:unsafe/1.
user:unsafe(loc(2, 1)).
user:unsafe(loc(2, 2)).

user:pathfind_move(loc(X, Y), loc(X1, Y), _, right) :- X < 4, X1 is X + 1.
user:pathfind_move(loc(X, Y), loc(X1, Y), _, left) :- X > 1, X1 is X - 1.
user:pathfind_move(loc(X, Y), loc(X, Y1), _, up) :- Y < 3, Y1 is Y + 1.
user:pathfind_move(loc(X, Y), loc(X, Y1), _, down) :- Y > 1, Y1 is Y - 1.

% safe(N): a move costs 1, N more into an unsafe square, which is
% counted; the estimate is the Manhattan distance.
user:pathfind_f_function(loc(X, Y), loc(X2, Y2), safe(N), C0, C, U0, U, E) :-
    (   user:unsafe(loc(X, Y))
    ->  U is U0 + 1, C is C0 + 1 + N
    ;   U = U0, C is C0 + 1
    ),
    E is abs(X - X2) + abs(Y - Y2).

:- begin_tests(pathfind6).

% Cheapest is straight through the unsafe squares when they cost nothing more.
test(optimistic, [true(P-C == [right, right, right]-3)]) :-
    pathfind(loc(1, 1), loc(4, 1), safe(0), inf, P, S),
    memberchk([totalcost, C], S).
% When unsafe squares cost 5 more, around them (up to row 3).
test(detour, [true(P == [up, up, right, right, right, down, down])]) :-
    pathfind(loc(1, 1), loc(4, 1), safe(5), inf, P, _).
% Limit 1: no node with an unsafe square on its path at all.
test(limit_excludes_unsafe, [true(P == [up, up, right, right, right, down, down])]) :-
    pathfind(loc(1, 1), loc(4, 1), safe(0), 1, P, S),
    memberchk([stacksize, 0], S).
test(stats_form, [true(integer(Q))]) :-
    pathfind(loc(1, 1), loc(4, 1), safe(0), inf, _, S),
    S = [[totalcost, 3], [stacksize, 1], [termvalue, Q]].
test(already_there, [true(P == [])]) :-
    pathfind(loc(3, 3), loc(3, 3), safe(0), inf, P, _).
test(unreachable, [fail]) :-
    pathfind(loc(1, 1), loc(9, 9), safe(0), 3, _, _).

:- end_tests(pathfind6).
