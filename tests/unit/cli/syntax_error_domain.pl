prim_action(step).
% broken on the next line
poss(step, true.
