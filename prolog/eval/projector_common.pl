:- module(projector_common,
          [ system_action/1,          % ?A
            before/2,                 % +H1, +H2
            assume/4,                 % +F, +V, +H, -H1
            domain/2,                 % ?V, +D
            getdomain/2               % +D, -L
          ]).
/** <module> What every projector answers the same way

The parts of the projector interface that do not depend on how a projector
represents what it knows: the cycle's system actions, histories as lists,
assumptions recorded in the history, and the domains of `pi` and `some`.
`bat` and `know` export these as their own.
*/

:- use_module(library(lists)).
:- use_module(library(error)).

%!  system_action(?A) is nondet.
%
%   A is handled by the cycle, never sent to a device.
system_action(e(_, _)).
system_action(stop_interrupts).
system_action(sim(_)).
system_action(wait).
system_action(halt_exec).
system_action(abort_exec).
system_action(break_exec).
system_action(pause_exec).
system_action(reset_exec).
system_action(debug_exec).
system_action(start_exec).
system_action(test(_)).

%!  before(+H1, +H2) is semidet.
%
%   History H1 is a prefix in time (a suffix of the list) of history H2.
before(H1, H2) :-
    append(_, H1, H2),
    !.

%!  assume(+F, +V, +H, -H1) is det.
%
%   H1 is H where fluent F is taken to have value V (known to have it, for
%   a possible-values projector) until an action changes it, recorded as
%   `e(F,V)`.
assume(F, V, H, [e(F, V)|H]).

%!  domain(?V, +D) is nondet.
%
%   V is an element of domain D: a list, or the name of a domain the
%   application defines as a list (`fl([1,2,3])`) or as a generator
%   (`location(L)`, `between(1,6)`).
domain(V, D) :-
    getdomain(D, L),
    member(V, L).

%!  getdomain(+D, -L) is det.
%
%   L is the list of the elements of domain D (see domain/2).
getdomain(D, L) :-
    is_list(D),
    !,
    L = D.
getdomain(D, L) :-
    must_be(callable, D),
    findall(X, call(user:D, X), Xs),
    (   Xs = [L0], is_list(L0)
    ->  L = L0
    ;   L = Xs
    ).
