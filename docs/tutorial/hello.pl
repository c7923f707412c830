% The smallest application: one action and a program that does it.
prim_action(say(hello)).
poss(say(_), true).
proc(main, [say(hello)]).
