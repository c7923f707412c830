:- module(legacy_flux,
          [ holds/3,                  % ?F, ?Z, -Zp
            not_holds/2,              % ?F, ?Z
            not_holds_all/2,          % ?F, ?Z
            duplicate_free/1,         % ?Z
            or/2,                     % +D, ?Z
            cancel/3,                 % +F, +Z1, -Z2
            update/4,                 % +Z1, +Pos, +Neg, -Z2
            knows/2,                  % +F, +Z
            knows_not/2,              % +F, +Z
            knows_val/3,              % ?X, +F, +Z
            knows/3,                  % +F, +S, +Z0
            knows_not/3,              % +F, +S, +Z0
            knows_val/4,              % ?X, +F, +S, +Z0
            res/3,                    % +S, +Z0, -Z
            execute/3,                % +E, +Z1, -Z2
            plan/3,                   % +Proc, -Plan, +Z0
            do/4,                     % +E, +S0, -S, +Z0
            op(950, xfy, #)
          ]).
/** <module> A FLUX kernel for SWI-Prolog

holds/2 is not exported: `user` has the evaluators' holds/2 already;
system/flux.pl defines user's holds/2 as this one for FLUX applications.

FLUX (Thielscher, "FLUX: A logic programming method for reasoning
agents", TPLP 5(4-5), 2005) represents what an agent knows of the world as
an *incomplete state*: an open list of the fluents known to hold, whose
unknown tail carries constraints:

  - not_holds(F, Z): fluent F is not in Z;
  - not_holds_all(F, Z): no instance of F is in Z (F's variables are
    universally quantified);
  - duplicate_free(Z): no fluent occurs twice in Z;
  - or(D, Z): at least one of the fluents of the list D holds in Z (an
    element eq(Xs, Ys) of D stands for "the argument lists Xs and Ys are
    equal").

Arguments of fluents are integers, finite-domain variables (library
clpfd) or atoms: an atom (or any other ground non-integer) takes part in
the arithmetic (dis)equalities as a code of its own (arg_code/2), so that
`has(arrow)` and `has(gold)` are told apart without clpfd type errors.

The application (in module `user`, as FLUX programs were written) gives
elementary_action/1, compound_action/1, perform/2 (run an action, get its
sensing values), state_update/4, execute_compound_action/3, and for the
planner plan_proc/2 and plan_cost/3.

Where this kernel decides more than a naive one: knows_val/3 also answers
when the value is fixed by the constraints without being bound by
propagation alone (it labels the finite-domain variables of X and checks
that every consistent labelling gives the same value).
*/

:- use_module(library(chr)).
:- use_module(library(clpfd)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- public holds/2.

% The guards below try unifications (may F be G?) and post trial
% constraints, inside \+: the variables they touch must not be locked.
:- chr_option(check_guard_bindings, off).

:- chr_constraint
    not_holds/2, not_holds_all/2, duplicate_free/1, or/2,
    cancel/2, cancelled/2, excluded/3.

                 /*******************************
                 *     CONSTRAINT HANDLING      *
                 *******************************/

% excluded(F, Z, R): R = yes when a constraint on the open tail Z says
% that F is not in Z outright (so binding Z to [F|_] would fail), else
% R = no. A query only: it asks the constraints of Z, and does not wake
% each of them as binding Z would (holds/2 on an open tail).
% The universal ones first: fewer, and they exclude whole families.
not_holds_all(F, Z) \ excluded(G, Z, R) <=> subsumes_term(F, G) | R = yes.
not_holds(F, Z) \ excluded(G, Z, R)     <=> F == G | R = yes.
excluded(_, _, R)                       <=> R = no.

% A constraint on a state moves down the list as the list becomes known.
not_holds(_, [])              <=> true.
not_holds(F, [G|Z])           <=> fluents_differ(exists, F, G), not_holds(F, Z).
not_holds_all(_, [])          <=> true.
not_holds_all(F, [G|Z])       <=> fluents_differ(forall, F, G), not_holds_all(F, Z).
duplicate_free([])            <=> true.
duplicate_free([F|Z])         <=> not_holds(F, Z), duplicate_free(Z).

% What a universal negation says already needs no constraint of its own.
not_holds_all(F, Z) \ not_holds(G, Z)     <=> subsumes_term(F, G) | true.
not_holds_all(F, Z) \ not_holds_all(G, Z) <=> subsumes_term(F, G) | true.

% Cancelling F forgets everything said of fluents that may be F.
cancel(F, Z) \ not_holds(G, Z) <=> \+ F \= G | true.
cancel(F, Z) \ or(D, Z)        <=> member(G, D), G \= eq(_, _), \+ F \= G | true.
cancel(F, Z), cancelled(F, Z)  <=> true.

% A disjunct known false is dropped.
not_holds(F, Z) \ or(D, Z) <=>
    select(G, D, D1), G \= eq(_, _), G == F | or(D1, Z).
not_holds_all(F, Z) \ or(D, Z) <=>
    select(G, D, D1), G \= eq(_, _), subsumes_term(F, G) | or(D1, Z).

% Everything else a disjunction can tell by itself (disjunction_step/3).
or(D, Z) <=> disjunction_step(D, Z, Goal) | call(Goal).

%   disjunction_step(+D, +Z, -Goal): or(D, Z) is equivalent to Goal, a
%   simpler constraint (or a Prolog goal). Fails when nothing simplifies:
%   the disjunction waits for Z or the variables of D to be bound.
disjunction_step([], _, fail) :- !.
disjunction_step(D, _, true) :-
    member(eq(Xs, Ys), D),
    \+ args_differ(exists, Xs, Ys),
    !.
disjunction_step(D, Z, or(D1, Z)) :-
    select(eq(Xs, Ys), D, D1),
    \+ args_equal(Xs, Ys),
    !.
disjunction_step([eq(Xs, Ys)], _, args_equal(Xs, Ys)) :- !.
disjunction_step(D, _, equalities_disjunction(D)) :-
    maplist(is_equality, D),
    !.
disjunction_step(D, Z, or(Eqs, [])) :-
    Z == [],
    !,
    include(is_equality, D, Eqs).
disjunction_step([G], Z, holds(G, Z)) :- !.
disjunction_step(D, Z, Goal) :-
    nonvar(Z),
    Z = [F|Z1],
    (   member(G, D), G \= eq(_, _), G == F
    ->  Goal = true
    ;   foldl(split_on_first(F), D, [], D1r),
        reverse(D1r, D1),
        Goal = or(D1, Z1)
    ).

is_equality(eq(_, _)).

%   A disjunct G of a disjunction over [F|Z]: G may be F itself (their
%   arguments equal), and may hold further down, in Z.
split_on_first(_, eq(Xs, Ys), Acc, [eq(Xs, Ys)|Acc]) :- !.
split_on_first(F, G, Acc, Acc1) :-
    (   \+ G \= F
    ->  G =.. [_|GArgs],
        F =.. [_|FArgs],
        Acc1 = [G, eq(GArgs, FArgs)|Acc]
    ;   Acc1 = [G|Acc]
    ).

                 /*******************************
                 *  (DIS)EQUALITY OF ARGUMENTS  *
                 *******************************/

%   fluents_differ(+Quantifier, +F, +G): post that fluent F is not G.
%   Under `forall` the variables of F are universally quantified: an
%   argument that is a variable of F can never make the two differ.
fluents_differ(Q, F, G) :-
    (   compound(F), compound(G)
    ->  F =.. [N|FArgs], G =.. [M|GArgs],
        (   N == M, length(FArgs, L), length(GArgs, L)
        ->  args_differ(Q, FArgs, GArgs)
        ;   true
        )
    ;   F \== G
    ).

%   args_differ(+Q, +Xs, +Ys): some Xi differs from Yi.
args_differ(Q, Xs, Ys) :-
    foldl(differ_pair(Q), Xs, Ys, [], Pairs),
    post_some_differ(Pairs).

differ_pair(forall, X, _, Pairs, Pairs) :-
    var(X),
    \+ fd_var(X),
    !.
differ_pair(Q, X, Y, Pairs0, Pairs) :-
    (   compound(X), compound(Y)
    ->  (   X =.. [N|XArgs], Y =.. [N|YArgs], same_length(XArgs, YArgs)
        ->  foldl(differ_pair(Q), XArgs, YArgs, Pairs0, Pairs)
        ;   Pairs = [differs|Pairs0]
        )
    ;   arg_code(X, CX), arg_code(Y, CY)
    ->  Pairs = [CX-CY|Pairs0]
    ;   X \= Y          % a variable and a compound term, or a clash
    ->  Pairs = [differs|Pairs0]
    ;   Pairs = [maybe|Pairs0]
    ).

% Pairs decided now are not posted: fewer reified constraints to keep.
post_some_differ(Pairs) :-
    (   memberchk(differs, Pairs)
    ->  true
    ;   memberchk(maybe, Pairs)
    ->  true          % an argument clpfd cannot compare: assume it may differ
    ;   exclude(equal_integers, Pairs, Open),
        (   member(X-Y, Open), integer(X), integer(Y)
        ->  true      % X =\= Y
        ;   Open = []
        ->  fail
        ;   Open = [X-Y]
        ->  X #\= Y
        ;   foldl(or_differ, Open, 0, Disj),
            Disj #= 1
        )
    ).

equal_integers(X-Y) :-
    integer(X), integer(Y), X =:= Y.

or_differ(X-Y, B0, B) :-
    B #<==> (B0 #\/ (X #\= Y)).

%   args_equal(+Xs, +Ys): Xi = Yi for every i.
args_equal(Xs, Ys) :-
    maplist(equal_arg, Xs, Ys).

equal_arg(X, Y) :-
    (   arg_code(X, CX), arg_code(Y, CY)
    ->  CX #= CY
    ;   X = Y
    ).

%   equalities_disjunction(+D): one of the eq(Xs, Ys) of D holds.
equalities_disjunction(D) :-
    foldl(or_equal, D, 0, B),
    B #= 1.

or_equal(eq(Xs, Ys), B0, B) :-
    foldl(and_equal, Xs, Ys, 1, Conj),
    B #<==> (B0 #\/ Conj).

and_equal(X, Y, B0, B) :-
    (   arg_code(X, CX), arg_code(Y, CY)
    ->  B #<==> (B0 #/\ (CX #= CY))
    ;   X == Y
    ->  B = B0
    ;   \+ X = Y
    ->  B = 0
    ;   B = B0   % compound arguments that may unify: not compared here
    ).

%   arg_code(+A, -C): the integer (or clpfd variable) A stands for in
%   arithmetic comparisons. Integers and variables stand for themselves;
%   any other ground term for a code of its own, far below any integer an
%   application uses.
arg_code(A, A) :-
    var(A),
    !.
arg_code(A, A) :-
    integer(A),
    !.
arg_code(A, C) :-
    ground(A),
    \+ compound(A),
    (   code_of(A, C0)
    ->  C = C0
    ;   flag(legacy_flux_codes, N, N + 1),
        C0 is -(10^15) - N,
        assertz(code_of(A, C0)),
        C = C0
    ).

:- dynamic code_of/2.

                 /*******************************
                 *            STATES            *
                 *******************************/

%!  holds(?F, ?Z) is nondet.
%
%   Fluent F holds in state Z: it is one of the fluents Z lists, or
%   (when Z's tail is unknown) Z's tail is made to contain it.
holds(F, Z) :-
    var(Z),
    !,
    may_add(F, Z),
    Z = [F|_].
holds(F, [F|_]).
holds(F, [G|Z]) :-
    F \== G,
    holds(F, Z).

%   may_add(+F, +Z): the open tail Z may be made to contain F.
may_add(F, Z) :-
    excluded(F, Z, R),
    R == no.

%!  holds(?F, ?Z, -Zp) is nondet.
%
%   As holds/2; Zp is Z without F.
holds(F, Z, Zp) :-
    var(Z),
    !,
    may_add(F, Z),
    Z = [F|Zp].
holds(F, [F|Z], Z).
holds(F, [G|Z], [G|Zp]) :-
    F \== G,
    holds(F, Z, Zp).

%!  cancel(+F, +Z1, -Z2) is det.
%
%   Z2 is Z1 without any fluent that may be F and without any constraint
%   about such fluents: what an action with an unknown effect on F leaves.
cancel(F, Z1, Z2) :-
    (   var(Z1)
    ->  cancel(F, Z1),
        cancelled(F, Z1),
        Z2 = Z1
    ;   Z1 = [G|Z],
        (   F \= G
        ->  Z2 = [G|Z3],
            cancel(F, Z, Z3)
        ;   cancel(F, Z, Z2)
        )
    ).

%!  update(+Z1, +Pos, +Neg, -Z2) is nondet.
%
%   State update: Z2 is Z1 without the fluents of Neg and with those of
%   Pos. A fluent whose truth is unknown in Z1 is cancelled first.
update(Z1, Pos, Neg, Z2) :-
    foldl(remove_fluent, Neg, Z1, Z),
    foldl(add_fluent, Pos, Z, Z2).

remove_fluent(F, Z, Z1) :-
    (   knows(F, Z)
    ->  holds(F, Z, Z1)
    ;   knows_not(F, Z)
    ->  Z1 = Z
    ;   cancel(F, Z, Z1),
        not_holds(F, Z1)
    ).

add_fluent(F, Z, Z1) :-
    (   knows_not(F, Z)
    ->  Z1 = [F|Z]
    ;   knows(F, Z)
    ->  Z1 = Z
    ;   cancel(F, Z, Z2),
        not_holds(F, Z2),
        Z1 = [F|Z2]
    ).

%!  knows(+F, +Z) is semidet.
%
%   F holds in every state the incomplete state Z may be.
knows(F, Z) :-
    \+ not_holds(F, Z).

%!  knows_not(+F, +Z) is semidet.
%
%   F holds in no state Z may be.
knows_not(F, Z) :-
    \+ holds(F, Z).

%!  knows_val(?X, +F, +Z) is nondet.
%
%   X (variables of F) has one value in every state Z may be, for some
%   fluent of Z that F matches: one solution per such known value.
knows_val(X, F, Z) :-
    holds(F, Z),
    known_value(X).

known_value(X) :-
    (   ground(X)
    ->  true
    ;   term_variables(X, Vs),
        maplist(finite_fd_var, Vs),
        findall(X, label(Vs), [X0|Xs]),
        maplist(==(X0), Xs),
        X = X0
    ).

finite_fd_var(V) :-
    fd_var(V),
    fd_size(V, Size),
    integer(Size).

                 /*******************************
                 *   REASONING ABOUT PLANS      *
                 *******************************/

%!  res(+S, +Z0, -Z) is nondet.
%
%   Z is the state the actions of S (most recent first) lead to from Z0,
%   by the application's state_update/4 (sensing values left open).
res([], Z, Z).
res([A|S], Z0, Z) :-
    res(S, Z0, Z1),
    user:state_update(Z1, A, Z, _).

%!  knows(+F, +S, +Z0) is semidet.
%!  knows_not(+F, +S, +Z0) is semidet.
%
%   After the actions S from Z0, F is known to hold (not to hold),
%   whatever S senses.
knows(F, S, Z0) :-
    \+ ( res(S, Z0, Z), not_holds(F, Z) ).

knows_not(F, S, Z0) :-
    \+ ( res(S, Z0, Z), holds(F, Z) ).

%!  knows_val(?X, +F, +S, +Z0) is nondet.
%
%   After the actions S from Z0, X has a known value, the same in every
%   result of S.
knows_val(X, F, S, Z0) :-
    once(res(S, Z0, Z)),
    findall(X, knows_val(X, F, Z), Candidates),
    list_to_set(Candidates, Values),
    member(X, Values),
    \+ ( res(S, Z0, Z1), not_holds(F, Z1) ).

                 /*******************************
                 *           ACTING             *
                 *******************************/

%!  execute(+E, +Z1, -Z2) is nondet.
%
%   Runs E from state Z1: an elementary action by the application's
%   perform/2 (which gets the sensing values) and state_update/4; a
%   list as a plan (a situation: its last element first, as plan/3 and
%   do/4 build it); anything else by execute_compound_action/3.
execute([], Z, Z) :- !.
execute([A|P], Z1, Z2) :-
    !,
    execute(P, Z1, Z),
    execute(A, Z, Z2).
execute(A, Z1, Z2) :-
    user:elementary_action(A),
    !,
    user:perform(A, Values),
    user:state_update(Z1, A, Z2, Values).
execute(A, Z1, Z2) :-
    user:execute_compound_action(A, Z1, Z2).

%!  plan(+Proc, -Plan, +Z0) is semidet.
%
%   Plan is the cheapest plan (plan_cost/3; the first found among equally
%   cheap ones) that the planning procedure Proc (plan_proc/2) yields from
%   Z0. Fails when there is none.
plan(Proc, Plan, Z0) :-
    format("Planning ...~n"),
    State = best(none, none),
    (   do(Proc, [], P, Z0),
        user:plan_cost(Proc, P, Cost),
        arg(2, State, Best),
        (   Best == none -> true ; Cost < Best ),
        nb_setarg(1, State, P),
        nb_setarg(2, State, Cost),
        fail
    ;   true
    ),
    arg(1, State, Found),
    Found \== none,
    Plan = Found.

%!  do(+E, +S0, -S, +Z0) is nondet.
%
%   The planning language: [] does nothing, [E1|E2] is a sequence, E1 # E2
%   a choice, a planning procedure (plan_proc/2) its body, ?(P) the test
%   P(Args..., S0, Z0), an elementary or compound action is added to the
%   situation: S is S0 with the actions of one run of E in front.
do([], S, S, _) :- !.
do([E|Es], S0, S, Z0) :-
    !,
    do(E, S0, S1, Z0),
    do(Es, S1, S, Z0).
do((E1 # E2), S0, S, Z0) :-
    !,
    (   do(E1, S0, S, Z0)
    ;   do(E2, S0, S, Z0)
    ).
do(E, S0, S, Z0) :-
    current_predicate(user:plan_proc/2),
    user:plan_proc(E, Body),
    !,
    do(Body, S0, S, Z0).
do(?(P), S0, S0, Z0) :-
    !,
    P =.. [Name|Args],
    append(Args, [S0, Z0], Args1),
    Test =.. [Name|Args1],
    call(user:Test).
do(A, S0, [A|S0], _) :-
    (   user:elementary_action(A)
    ->  true
    ;   current_predicate(user:compound_action/1),
        user:compound_action(A)
    ).
