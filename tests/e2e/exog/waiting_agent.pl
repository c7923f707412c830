% An agent that does nothing but wait for exogenous events, so that every
% event sent to the port ends up in its history (and in the trace). Its
% system interrupts end the run on `halt` or `abort` from the port.
exog_action(e(C, I)) :- integer(C), integer(I).
exog_action(ping).
exog_action(on(N)) :- integer(N), N >= 1, N =< 6.
exog_action(heat).

prim_action(A) :- exog_action(A).
poss(A, true) :- exog_action(A).

proc(main, prioritized_interrupts([interrupt(true, wait)])).
