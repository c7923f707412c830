% Facts and goals the engine-layer tests query.
fixture_fact(1).
fixture_fact(2).
fixture_fact(3).

spin_forever :- repeat, fail.

count_to(N) :- between(1, N, I), I >= N, !.
