:- module(legacy_eval,
          [ domain/2,                 % ?V, +D
            getdomain/2,              % +D, -L
            rdomain/2,                % ?V, +D
            holds/2,                  % +Cond, +H
            now/1,                    % -H
            update_now/1,             % +H
            currently/2               % ?F, ?V
          ]).
/** <module> What the legacy evaluators gave applications in `user`

The legacy projectors (2002-2015 Eval/evalbat.pl and Eval/eval_know.pl,
2024-25 eval/eval_bat.pl and eval/eval_know.pl) were consulted into
`user`, so applications called their predicates unqualified: a domain
declares `floor(N) :- domain(N, fl)`, an agent's path planner asks
`now(H), holds(visited(L) = true, H)`, a fast test reads the progressed
database with `currently(isPit(L), false)`. The files of system/ that
stand for those evaluators import this module into `user`; it answers
through the selected projector (prolog/eval/projector.pl).

now/1 is the history the running program is at: the cycle's history at
the step being computed, whatever hypothetical histories a search or a
condition is exploring below it. It is noted when the cycle calls
transfinal:trans/4 or transfinal:final/2 (at the outermost level only).
*/

:- use_module(library(random)).
:- use_module(library(prolog_wrap)).

%!  domain(?V, +D) is nondet.
%
%   V is an element of domain D: a list, the name of a list fact
%   (`fl(L)`) or of a generator (`location(L)`).
domain(V, D) :-
    projector:domain(V, D).

%!  getdomain(+D, -L) is det.
%
%   L is the list of the elements of domain D (see domain/2).
getdomain(D, L) :-
    projector:getdomain(D, L).

%!  rdomain(?V, +D) is nondet.
%
%   As domain/2, the elements in a random order.
rdomain(V, D) :-
    projector:getdomain(D, L),
    random_permutation(L, Shuffled),
    member(V, Shuffled).

%!  holds(+Cond, +H) is nondet.
%
%   Cond holds at history H for the selected projector: true under a basic
%   action theory (closed world), possibly true (in some possible state)
%   under possible values. Free variables of Cond are bound, once per way
%   it holds.
holds(C, H) :-
    projector:possibly(C, H).

%!  now(-H) is det.
%
%   H is the history the running program is at (most recent action
%   first; what was rolled forward is in the database). `[]` outside a
%   step of the cycle.
now(H) :-
    (   catch(b_getval(legacy_now, H0), error(existence_error(_, _), _), fail),
        H0 \== '$none'
    ->  H = H0
    ;   H = []
    ).

%!  update_now(+H) is det.
%
%   The legacy interpreter's update_now/1: H is now/1's history from now
%   on, in this thread. Prolog agents (FLUX main files, in a thread of
%   their own, agent.pl) keep their own record of what they did with it;
%   the cycle's steps set now/1 themselves.
update_now(H) :-
    nb_setval(legacy_now, H).

%!  currently(?F, ?V) is nondet.
%
%   Fluent F has value V in the current database (the initial situation
%   progressed through every action rolled forward): one solution per
%   fluent and value, a possible value under possible values.
currently(F, V) :-
    projector:current_projector(M),
    M:has_val(F, V, []),
    V \== '$unknown'.

                 /*******************************
                 *        THE CURRENT STEP       *
                 *******************************/

% The cycle makes each step with one call of transfinal:next_step/5 from
% C; the history is noted there, in a backtrackable global variable: no
% copy, gone with the step, and not changed by the steps a search tries
% (they call trans/4 and final/2, not next_step/5).
:- public note_now/1.
note_now(H) :-
    b_setval(legacy_now, H).

wrap_step_predicates :-
    (   (   wrapped_step
        ;   \+ current_predicate(transfinal:next_step/5)
        )
    ->  true
    ;   wrap_predicate(transfinal:next_step(_, H, _, _, _), legacy_now, W, (legacy_eval:note_now(H), W)),
        assertz(wrapped_step)
    ).

:- dynamic wrapped_step/0.
:- initialization(wrap_step_predicates).
