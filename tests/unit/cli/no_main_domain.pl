% a bare domain without proc(main, _)
prim_action(step).
poss(step, true).
