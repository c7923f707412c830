:- module(roll_policy,
          [ set_policy/2,             % +Projector, +Policy
            policy/2,                 % +Projector, -Policy
            update_policy/1,          % +Projector
            must_roll/2,              % +Projector, +H
            can_roll/2,               % +Projector, +H
            kept_actions/2,           % +Projector, -N
            split_history/4,          % +N, +H, -Keep, -Old
            longer_than/2             % +H, +N
          ]).
/** <module> When a projector rolls its database forward

Progression (manual §3.1, §4.2) is asked for by a policy `roll(L, M, N)`:
the database may be rolled once the history is longer than L, must be once
it is longer than M, and the last N actions stay in the history; `off`
never rolls. The policy in force for a projector is the one set with
set_policy/2, else the domain's roll_parameters/3, else the projector's
own `default_roll_policy/1`. The cycle asks must_roll/can_roll at every
step, so the limits are kept in a fact, computed only when the policy may
change (update_policy/1).
*/

:- use_module(library(error)).
:- use_module(library(lists)).

:- dynamic chosen/2.                  % Projector, Policy: set explicitly
:- dynamic limits/4.                  % Projector, L, M, N: of the policy in force (-1: off)

%!  set_policy(+Projector, +Policy) is det.
%
%   Policy is `default` (forget an explicit choice), `off` or
%   `roll(L,M,N)` with non-negative integers.
set_policy(_, P) :-
    var(P),
    !,
    instantiation_error(P).
set_policy(Projector, default) :-
    !,
    retractall(chosen(Projector, _)),
    update_policy(Projector).
set_policy(Projector, off) :-
    !,
    choose(Projector, off).
set_policy(Projector, roll(L, M, N)) :-
    !,
    must_be(nonneg, L),
    must_be(nonneg, M),
    must_be(nonneg, N),
    choose(Projector, roll(L, M, N)).
set_policy(_, P) :-
    domain_error(roll_policy, P).

choose(Projector, Policy) :-
    retractall(chosen(Projector, _)),
    assertz(chosen(Projector, Policy)),
    update_policy(Projector).

%!  policy(+Projector, -Policy) is det.
%
%   Policy is the policy in force for Projector: `off` or `roll(L,M,N)`.
policy(Projector, P) :-
    chosen(Projector, P0),
    !,
    P = P0.
policy(_, roll(L, M, N)) :-
    current_predicate(user:roll_parameters/3),
    user:roll_parameters(L, M, N),
    !.
policy(Projector, P) :-
    Projector:default_roll_policy(P).

%!  update_policy(+Projector) is det.
%
%   Recomputes the limits read at every step (-1 when rolling is off).
%   Call it when the policy may have changed: at initializeDB/0, since the
%   domain's roll_parameters/3 may have been loaded since.
update_policy(Projector) :-
    policy(Projector, P),
    (   P = roll(L, M, N)
    ->  true
    ;   L = -1, M = -1, N = -1
    ),
    retractall(limits(Projector, _, _, _)),
    assertz(limits(Projector, L, M, N)).

%!  must_roll(+Projector, +H) is semidet.
%
%   H is longer than the policy's M: the database must be rolled forward.
must_roll(Projector, H) :-
    limits(Projector, _, M, _),
    M >= 0,
    longer_than(H, M).

%!  can_roll(+Projector, +H) is semidet.
%
%   H is longer than the policy's L: rolling is worth it in idle time.
can_roll(Projector, H) :-
    limits(Projector, L, _, _),
    L >= 0,
    longer_than(H, L).

%!  kept_actions(+Projector, -N) is semidet.
%
%   Rolling keeps the last N actions in the history; fails when rolling
%   is off.
kept_actions(Projector, N) :-
    limits(Projector, _, _, N),
    N >= 0.

%!  split_history(+N, +H, -Keep, -Old) is det.
%
%   Keep is the first (most recent) N entries of H, Old the rest.
split_history(0, H, [], H) :- !.
split_history(_, [], [], []) :- !.
split_history(N, [A|H], [A|Keep], Old) :-
    N1 is N - 1,
    split_history(N1, H, Keep, Old).

%!  longer_than(+H, +N) is semidet.
%
%   List H has more than N elements. The cycle asks at every step: the
%   list is measured by '$skip_list'/3 (C, the length of the list part of
%   H, a partial or cyclic list too), where walking it element by element
%   in Prolog cost more than the rest of the step's projector calls.
longer_than(H, N) :-
    '$skip_list'(Length, H, _),
    Length > N.
