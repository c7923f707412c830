% Facts and goals the engine-layer tests query.
fixture_fact(1).
fixture_fact(2).
fixture_fact(3).

spin_forever :- repeat, fail.

% Busy for S seconds of wall time, then succeeds.
spin_seconds(S) :- get_time(T0), repeat, get_time(T), T - T0 >= S, !.

count_to(N) :- between(1, N, I), I >= N, !.
