% On `go`, a step whose test is the run's first call to print_term/2: SWI
% autoloads its library then (some 60 ms of loading). `ev`, sent while
% that runs, interrupts the step; then come b, the same test again, and a.
% The interrupted autoload must leave the library whole (it once left
% print_term's own select_option/3 undefined: the second test faulted the run).
prim_action(started).
prim_action(b).
prim_action(a).
poss(started, true).
poss(b, true).
poss(a, true).
exog_action(go).
exog_action(ev).

printed :- with_output_to(string(_), print_term(f(x, [y]), [])).

proc(main, prioritized_interrupts(
    [ interrupt(and(haveExecuted(ev), neg(haveExecuted(b))), [b, ?(printed), a, halt_exec]),
      interrupt(and(haveExecuted(go), neg(haveExecuted(started))), [started, ?(printed)]),
      interrupt(true, wait)
    ])).
