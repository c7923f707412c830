:- module(autoload_guard, []).
/** <module> Autoloading that a step interrupt cannot leave half done

The first call to a library predicate autoloads it (an application's
unqualified delete/3, a library's own lazily imported select_option/3).
When the step interrupt (an exogenous event, a stop request) threw into
SWI-Prolog's autoloader at the wrong moment, the predicate stayed
undefined for the rest of the run, and the next call to it faulted the
run: "prolog_pretty_print:print_term/2: Unknown procedure:
prolog_pretty_print:select_option/3", seen with an event arriving while a
step first printed a term.

SWI-Prolog asks the user:exception/3 hook before it autoloads an
undefined predicate. This clause does the autoload itself, as SWI would
('$autoload'/1, unless the `autoload` flag is false), inside sig_atomic/1:
the interrupt is held until the predicate is defined or known to be
missing, and is then delivered at the retried call, with nothing half
done. When no library defines the predicate, the clause fails and SWI
goes on as always (its own autoload attempt, then the existence error).
*/

:- multifile user:exception/3.
user:exception(undefined_predicate, Predicate, retry) :-
    \+ current_prolog_flag(autoload, false),
    (   Predicate = Module:Name/Arity
    ->  true
    ;   Predicate = Name/Arity,
        Module = user
    ),
    sig_atomic(system:'$autoload'(Module:Name/Arity)).
