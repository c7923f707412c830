% A domain for long runs (tests/bench/soak_rss.sh, tests/e2e/soak/): one
% plain action that counts itself, and exogenous events (`go` ends a wait).
% Programs: while(count < N, tick), or [while(count < N, tick), wait, ...].
prim_fluent(count).
initially(count, 0).

exog_action(go).
exog_action(ping).

prim_action(tick).
prim_action(A) :- exog_action(A).

poss(tick, true).
poss(A, true) :- exog_action(A).

causes_val(tick, count, N, N is count + 1).

proc(main, while(count < 1000, tick)).
