% The step benchmark's domain: 10 functional fluents, one action per fluent
% that increments it, and a loop that never ends by itself (the benchmark
% stops the run once it has what it measures).
fluent_index(I) :- between(1, 10, I).

prim_fluent(counter(I)) :- fluent_index(I).
initially(counter(I), 0) :- fluent_index(I).

prim_action(inc(I)) :- fluent_index(I).
poss(inc(I), true) :- fluent_index(I).
causes_val(inc(I), counter(I), V, V is counter(I) + 1).

proc(main, while(true, [inc(1), inc(2), inc(3), inc(4), inc(5),
                        inc(6), inc(7), inc(8), inc(9), inc(10)])).
