% A domain for long runs (tests/bench/soak_rss.sh, tests/e2e/soak/): one
% plain action that counts itself, and an exogenous event that ends a wait.
% Programs: while(count < N, tick), or [while(count < N, tick), wait, ...].
prim_fluent(count).
initially(count, 0).

prim_action(tick).
poss(tick, true).
causes_val(tick, count, N, N is count + 1).

exog_action(go).
exog_action(ping).
prim_action(A) :- exog_action(A).
poss(A, true) :- exog_action(A).

proc(main, while(count < 1000, tick)).
