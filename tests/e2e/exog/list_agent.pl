% An agent that waits and keeps every event it has seen in a list fluent:
% each event's effect appends to the list, so rolling the database forward
% through a large batch of events costs time quadratic in the batch
% (e2e.exog/sigterm_during_roll).
exog_action(e(I)) :- integer(I).
prim_action(A) :- exog_action(A).
poss(A, true) :- exog_action(A).

prim_fluent(seen).
initially(seen, []).
causes_val(e(I), seen, L, append(seen, [I], L)).

proc(main, prioritized_interrupts([interrupt(true, wait)])).
