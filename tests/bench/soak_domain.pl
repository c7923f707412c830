% A domain for long runs (tests/bench/soak_rss.sh, tests/e2e/soak/): one
% plain action that counts itself, and exogenous events (any ends a wait;
% `go` is counted, so that a wait may last until the N-th go).
% Programs: while(count < N, tick), or [while(count < N, tick), wait, ...],
% or [..., while(gos < N, wait), ...].
prim_fluent(count).
prim_fluent(gos).
initially(count, 0).
initially(gos, 0).

exog_action(go).
exog_action(ping).

prim_action(tick).
prim_action(A) :- exog_action(A).

poss(tick, true).
poss(A, true) :- exog_action(A).

causes_val(tick, count, N, N is count + 1).
causes_val(go, gos, N, N is gos + 1).

proc(main, while(count < 1000, tick)).
