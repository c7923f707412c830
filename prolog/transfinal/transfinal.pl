:- module(transfinal,
          [ trans/4,                  % +E, +H, -E1, -H1
            final/2,                  % +E, +H
            next_step/5,              % +E, +H, -Kind, -E1, -H1
            ttrans/4,                 % +E, +H, -E1, -H1
            ttrans/5,                 % +E, +H, -E1, -H1, +Max
            trans_star/4,             % +E, +H, -E1, -H1
            tfinal/2,                 % +E, +H
            do/3,                     % +E, +H, -H1
            holds/2,                  % +Cond, +H
            subv/4,                   % +Name, +X, +T, -T1
            application_action/1      % +A
          ]).
/** <module> The IndiGolog transition system

trans/4 and final/2 for every construct of docs/language.md, in the order of
alternatives it prescribes (online execution commits to the first step).
The constructs are grouped by family, one file each: golog.pl (sequence,
tests, choice, conditionals, loops, pi, procedures, primitive actions),
congolog.pl (concurrency, interrupts, gexec, goal, atomic, sync),
search.pl (search, searchn, commit), conditional.pl (searchc, branch:
conditional plans) and extensions.pl (time, sim, wait, abort, system
actions, exogint, gexec2).

Every condition is evaluated by the projector (eval/3). The domain is read
from module `user`. A term that is no construct is a procedure call when
the domain has proc/2 for it (the first matching clause), else a primitive
action. A term that is none of these (no construct, no proc/2 clause and no
prim_action/1 or exog_action/1 clause for its name and arity) raises
`error(existence_error(program, Term), _)`: a misspelt construct or action
stops the run with its name instead of failing a branch silently.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(random)).
:- use_module(library(time)).
:- use_module('../eval/projector').
:- use_module('../eval/bat', [subv/4]).

:- discontiguous trans_c/4, final_c/2, construct/1.

%   reseed_random is det.
%
%   With a journal (--journal, docs/journal.md) the cycle names the seed of
%   each step (nb_setval(transfinal_step_seed, Seed)); the step's first
%   random choice seeds the generator with it, so that a replayed step
%   (and a step computed again after an interrupting event) chooses as the
%   first time did. Seeding costs about half a millisecond: only steps that
%   choose at random pay it. Without a journal: the generator as it is.
reseed_random :-
    (   nb_current(transfinal_step_seed, Seed),
        integer(Seed)
    ->  nb_setval(transfinal_step_seed, seeded),
        set_random(seed(Seed))
    ;   true
    ).

:- include(golog).
:- include(congolog).
:- include(search).
:- include(extensions).
:- include(conditional).

%!  trans(+E, +H, -E1, -H1) is nondet.
%
%   Configuration (E,H) can make one step to (E1,H1). H1 is H, or H with
%   one more action at its front.
trans(E, _, _, _) :-
    var(E),
    !,
    instantiation_error(E).
trans(E, H, E1, H1) :-
    construct(E),
    !,
    trans_c(E, H, E1, H1).
trans(E, H, E1, H1) :-
    proc_body(E, Body),
    !,
    trans(Body, H, E1, H1).
trans(A, H, [], [A1|H]) :-
    action_args(A, A1, H),
    (   primitive_action(A1)
    *-> possible(A1, H)
    ;   known_action(A),
        fail
    ).

%!  next_step(+E, +H, -Kind, -E1, -H1) is semidet.
%
%   The cycle's step in one call: Kind is `final` when (E,H) may legally
%   terminate (E1, H1 left unbound), else `trans` and (E1,H1) is the first
%   transition of trans/4; fails when there is neither.
next_step(E, H, Kind, E1, H1) :-
    (   final(E, H)
    ->  Kind = final
    ;   trans(E, H, E1, H1)
    ->  Kind = trans
    ).

%!  final(+E, +H) is semidet.
%
%   Configuration (E,H) may legally terminate.
final(E, _) :-
    var(E),
    !,
    instantiation_error(E).
final(E, H) :-
    construct(E),
    !,
    final_c(E, H).
final(E, H) :-
    proc_body(E, Body),
    !,
    final(Body, H).
final(A, _) :-
    known_action(A),
    fail.

%   known_action(+A): A may be an action of the domain (some prim_action/1
%   or exog_action/1 clause is about its name and arity; whether A itself
%   is one is decided later, by value); otherwise A is no program at all.
%   A itself is asked first (a guard such as `prim_action(step(N)) :-
%   integer(N).` needs the argument); then A's most general form, which
%   sees through catch-all clauses (`prim_action(A) :- exog_action(A).`); an error there
%   (a body that needs its argument bound) counts as "maybe". Names found
%   are remembered: final/2 asks this of every action it meets. Only
%   errors are caught: the cycle's interrupt, which may fall in the
%   application's clause, ends the step and is not remembered as "maybe".
known_action(A) :-
    (   builtin_action(A)
    ->  true
    ;   callable(A),
        functor(A, Name, Arity),
        (   known_functor(Name, Arity)
        ->  true
        ;   (   declares(prim_action, A)
            ;   declares(exog_action, A)
            ;   functor(General, Name, Arity),
                (   declares(prim_action, General)
                ;   declares(exog_action, General)
                )
            )
        ->  assertz(known_functor(Name, Arity))
        )
    ->  true
    ;   unknown_program(A)
    ).

:- dynamic known_functor/2.

declares(Declaration, General) :-
    current_predicate(user:Declaration/1),
    Head =.. [Declaration, General],
    catch(\+ \+ user:Head, error(_, _), true).

unknown_program(A) :-
    (   callable(A)
    ->  existence_error(program, A)
    ;   type_error(program, A)
    ).

% construct(?Pattern): one fact per construct, indexed on the term (trans/4
% and final/2 call it directly: a wrapper was one more call at every level).

proc_body(E, Body) :-
    current_predicate(user:proc/2),
    user:proc(E, Body),
    !.

primitive_action(A) :-
    builtin_action(A),
    !.
primitive_action(A) :-
    current_predicate(user:prim_action/1),
    user:prim_action(A).

% set(F)/unset(F) name the fluent F: only F's arguments are evaluated.
action_args(A, A1, H) :-
    builtin_action(A),
    !,
    A =.. [Op, F],
    calc_arg(F, F1, H),
    A1 =.. [Op, F1].
action_args(A, A1, H) :-
    calc_arg(A, A1, H).

builtin_action(set(_)).
builtin_action(unset(_)).

possible(A, _) :-
    builtin_action(A),
    !.
possible(A, H) :-
    current_predicate(user:poss/2),
    user:poss(A, C),
    holds(C, H).

%!  application_action(+A) is semidet.
%
%   A has the name of one of the cycle's system actions but the
%   application declares it as its own primitive action (a
%   `prim_action(A)` fact): the vanilla interpreters' stop_interrupts,
%   which their applications execute with their own execute/2. The
%   cycle then executes A like any domain action.
application_action(A) :-
    atom(A),
    current_predicate(user:prim_action/1),
    catch(clause(user:prim_action(A), true), error(_, _), fail),
    !.

%!  holds(+Cond, +H) is nondet.
%
%   Cond is true at H for the projector (`eval(Cond, H, true)`).
holds(true, _) :-
    !.
holds(C, H) :-
    eval(C, H, true).

%!  ttrans(+E, +H, -E1, -H1) is nondet.
%
%   Reflexive transitive closure of trans/4.
ttrans(E, H, E, H).
ttrans(E, H, E1, H1) :-
    trans(E, H, E2, H2),
    ttrans(E2, H2, E1, H1).

%!  trans_star(+E, +H, -E1, -H1) is nondet.
%
%   Same as ttrans/4.
trans_star(E, H, E1, H1) :-
    ttrans(E, H, E1, H1).

%!  ttrans(+E, +H, -E1, -H1, +Max) is nondet.
%
%   Reflexive transitive closure of trans/4 in at most Max steps.
ttrans(E, H, E, H, Max) :-
    must_be(nonneg, Max).
ttrans(E, H, E1, H1, Max) :-
    Max > 0,
    trans(E, H, E2, H2),
    Max1 is Max - 1,
    ttrans(E2, H2, E1, H1, Max1).

%!  tfinal(+E, +H) is semidet.
%
%   (E,H) is final, or becomes final by steps that add no action.
tfinal(E, H) :-
    final(E, H),
    !.
tfinal(E, H) :-
    trans(E, H, E1, H1),
    H1 == H,
    tfinal(E1, H),
    !.

%!  do(+E, +H, -H1) is nondet.
%
%   Offline execution: H1 is a history at which E, started at H, reaches
%   a final configuration. Tries final before trans at every step, like
%   the cycle, and backtracks over the alternatives.
do(E, H, H1) :-
    final(E, H),
    H1 = H.
do(E, H, H1) :-
    trans(E, H, E1, H2),
    do(E1, H2, H1).
