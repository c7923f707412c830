:- module(know,
          [ eval/3,                   % +Cond, +H, ?Bool
            possibly/2,               % +Cond, +H
            initializeDB/0,
            finalizeDB/0,
            handle_sensing/4,         % +A, +H, +S, -H1
            sensing/2,                % +A, -Outcomes
            may_sense/0,
            sensed/3,                 % +A, -S, +H
            domain/2,                 % ?V, +D
            getdomain/2,              % +D, -L
            calc_arg/3,               % +A, -A1, +H
            before/2,                 % +H1, +H2
            assume/4,                 % +F, +V, +H, -H1
            system_action/1,          % ?A
            must_roll/1,              % +H
            can_roll/1,               % +H
            roll_db/2,                % +H, -H1
            debug_snapshot/2,         % +H, -Pairs
            set_roll_policy/1,        % +Policy
            forget_executed/1,        % +A
            roll_policy/1,            % -roll(L,M,N) or off
            has_val/3                 % ?F, ?V, +H
          ]).
/** <module> Possible values: acting under incomplete knowledge

The projector of docs/language.md §2 (manual §4.2, the Wumpus world). The agent
does not know the initial state: each fluent has a *set of possible
values*. The domain lives in module `user`: fun_fluent/1 (also
prim_fluent/1, rel_fluent/1), initially/2 (every clause gives one
possible initial value), causes/4, settles/5, rejects/5, senses/1,
cache/1, proc/2, roll_parameters/3.

The possible states are the combinations of the fluents' possible values
(each fluent is taken independently of the others). A condition is
*possibly true* when it holds in some possible state and *known* when it
holds in every one: known(C) is "neg(C) is not possibly true". neg(C) is
first pushed inward (negation normal form, nnf/2): neg(and) is or(neg,
neg), neg(some) is all(neg), ... so that only atoms are negated. An atom
(a Prolog goal with fluents as subterms) is possibly true when some choice
of possible values for its fluents makes the goal true. Treating fluents
independently over-approximates what is possible, so what is found known
is known.

Effects:

  - causes(A, F, V, C): after A, every V for which C is possibly true is
    possible for F; the old values stay possible where no clause for A
    and F might apply (C may bind V and the arguments of F).
  - settles(S, Out, F, V, C): after sensing action S with outcome Out
    (recorded as e(S, Out)), F is known to be V, when C is known (the
    first such law applies).
  - rejects(S, Out, F, V, C): after e(S, Out), a possible value V of F
    is no longer possible when C, with V bound to that value, is known. A sensing outcome that would leave a fluent
    with no possible value at all contradicts the model; it is ignored
    (the fluent keeps its values), so the agent never believes anything
    vacuously.

Extensions of conditions: know(C) and kwhether(C) (C is known; C or
neg(C) is known), apply(P, Args) (call P with Args appended, fluents
replaced), findall_known(T, C, L) (L lists T for every instance of C that
is known; T an atom name or a variable), haveExecuted(A) and
interrupts_running as in the bat projector.

Progression (roll_db/2) replaces the possible-value sets of the database
by those after the rolled actions, so a step costs the same at any length
of the run; executed actions, last outcomes and the last action are kept.
*/

:- use_module(projector_common, [ system_action/1, before/2, assume/4, domain/2, getdomain/2 ]).
:- use_module(roll_policy, [ kept_actions/2, split_history/4, longer_than/2 ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(solution_sequences)).

:- dynamic
    db_pv/3,              % Hash, Fluent, Values: current possible values
    db_executed/1,        % an action rolled past
    db_sensed/2,          % Action, Outcome: last outcome of a rolled sensing action
    db_last/1,            % the most recent action rolled past
    cached_pv/2,          % Hash of Fluent-History, Values
    instances_memo/3,     % Key, History, List: findall_known/3 results
    defined/1,            % Name/Arity of a domain predicate that exists
    fluent_key/3,         % Name, Arity, sure|check: declared fluents
    any_fluent_key/0,     % some declaration has a variable head
    no_cache/0,           % cache/1 never succeeds
    warned_missing/1,     % a fluent found without an initial value (warned once)
    initialized/0.

% The progressed database is part of a run's state, for the journal's
% snapshots (prolog/daemon/run_snapshot.pl); the caches are not.
:- multifile run_snapshot:state_predicate/1.
run_snapshot:state_predicate(know:db_pv/3).
run_snapshot:state_predicate(know:db_executed/1).
run_snapshot:state_predicate(know:db_sensed/2).
run_snapshot:state_predicate(know:db_last/1).
run_snapshot:state_predicate(know:warned_missing/1).

%!  default_roll_policy(-Policy) is det.
%
%   roll(0, 0, 0): the database is progressed through every action before
%   the next step (as for the bat projector).
default_roll_policy(roll(0, 0, 0)).

                 /*******************************
                 *        INITIALIZATION        *
                 *******************************/

%!  initializeDB is det.
%
%   Reset the database to the domain's initial possible values: forget
%   every progressed value, the rolled-past actions and outcomes, and the
%   cache; index the domain's declarations.
initializeDB :-
    retractall(db_pv(_, _, _)),
    retractall(db_executed(_)),
    retractall(db_sensed(_, _)),
    retractall(db_last(_)),
    retractall(cached_pv(_, _)),
    retractall(instances_memo(_, _, _)),
    retractall(warned_missing(_)),
    index_domain,
    index_fluents,
    roll_policy:update_policy(know),
    retractall(initialized),
    assertz(initialized).

%!  finalizeDB is det.
%
%   Release the database built by initializeDB/0 and roll_db/2.
finalizeDB :-
    initializeDB,
    retractall(initialized).

ensure_initialized :-
    initialized,
    !.
ensure_initialized :-
    initializeDB.

domain_predicates([ prim_fluent/1, fun_fluent/1, rel_fluent/1, initially/2,
                    causes/4, settles/5, rejects/5, senses/1, cache/1,
                    proc/2 ]).

index_domain :-
    retractall(defined(_)),
    domain_predicates(PIs),
    forall(( member(PI, PIs), current_predicate(user:PI) ),
           assertz(defined(PI))).

index_fluents :-
    retractall(fluent_key(_, _, _)),
    retractall(any_fluent_key),
    forall(fluent_decl_clause(F, Body), index_fluent(F, Body)),
    retractall(no_cache),
    (   \+ ( defined(cache/1), clause(user:cache(_), Body), Body \== fail )
    ->  assertz(no_cache)
    ;   true
    ).

fluent_decl_clause(F, Body) :-
    member(Decl, [prim_fluent, fun_fluent, rel_fluent]),
    defined(Decl/1),
    Head =.. [Decl, F],
    clause(user:Head, Body).

index_fluent(F, _) :-
    var(F),
    !,
    ( any_fluent_key -> true ; assertz(any_fluent_key) ).
index_fluent(F, Body) :-
    functor(F, N, A),
    (   Body == true,
        F =.. [_|Args],
        maplist(var, Args),
        sort(Args, Set),
        length(Set, A)
    ->  retractall(fluent_key(N, A, _)),
        assertz(fluent_key(N, A, sure))
    ;   fluent_key(N, A, _)
    ->  true
    ;   assertz(fluent_key(N, A, check))
    ).

% fluent(+T): T is a fluent of the domain (without binding T).
fluent(T) :-
    callable(T),
    functor(T, N, A),
    (   fluent_key(N, A, Kind)
    ->  ( Kind == sure -> true ; \+ \+ declared_instance(T) )
    ;   any_fluent_key,
        \+ \+ declared_instance(T)
    ).

declared_instance(F) :-
    member(Decl, [fun_fluent, rel_fluent, prim_fluent]),
    defined(Decl/1),
    G =.. [Decl, F],
    call(user:G).

                 /*******************************
                 *          CONDITIONS          *
                 *******************************/

%!  eval(+Cond, +H, ?Bool) is nondet.
%
%   Bool is `true` when Cond is known at H (true in every possible
%   state), `false` when neg(Cond) is known, and, asked with an unbound
%   Bool, `unknown` when neither is. With Bool = true a non-ground Cond is
%   instantiated, once per distinct instance that is known.
eval(C, H, B) :-
    ensure_initialized,
    (   B == true
    ->  kholds(C, H)
    ;   B == false
    ->  kholds(neg(C), H)
    ;   var(B)
    ->  (   kholds(C, H)
        ->  B = true
        ;   kholds(neg(C), H)
        ->  B = false
        ;   B = unknown
        )
    ;   must_be(oneof([true, false, unknown]), B)
    ).

%!  possibly(+Cond, +H) is nondet.
%
%   Cond is possibly true at H: it holds in some possible state (binding
%   its free variables, once per way it holds). The legacy holds/2 of
%   eval_know, which applications call for a weaker test than know.
possibly(C, H) :-
    ensure_initialized,
    nnf(C, N),
    ptrue(N, H).

% kholds(+C, +H): C is known at H; instantiates a non-ground C by the
% instances that are possibly true, keeping those that are known. The
% known check is made on the expanded instance, so the variables local to
% a proc abbreviation keep the witness found (known(C(W)) for a witness W
% of "some W, C(W)" is enough).
kholds(C, H) :-
    ground(C),
    !,
    known(C, H).
kholds(C, H) :-
    nnf(C, N),
    distinct(C, candidate(N, H)),
    known_nnf(N, H).

known_nnf(N, H) :-
    nnf_neg(N, NN),
    \+ ptrue(NN, H).

% candidate(+N, +H): binds the free variables of N (in NNF) to values
% that may make it true: a superset of those that do (an instance that is
% known holds in every possible state, so in each one the search meets).
% The subformulas of a conjunction are made true in one state (the
% fluent values chosen for the first are those of the second): a variable
% bound by `locWumpus = r` is then tried with the value that bound it,
% not with every value of the fluent again. A subformula that has become
% ground is tried once.
candidate(N, H) :-
    candidate(N, H, [], _).

candidate(N, H, S0, S) :-
    ground(N),
    !,
    ptrue(N, H, S0, S),
    !.
candidate(and(A, B), H, S0, S) :- !, candidate(A, H, S0, S1), candidate(B, H, S1, S).
candidate(or(A, B), H, S0, S) :- !, ( candidate(A, H, S0, S) ; candidate(B, H, S0, S) ).
candidate(some(V, D, C), H, S0, S) :- !, instance_in(V, D, C, C1), candidate(C1, H, S0, S).
candidate(N, H, S0, S) :- ptrue(N, H, S0, S).

known(C, H) :-
    nnf(neg(C), N),
    \+ ptrue(N, H).

%!  nnf(+C, -N) is det.
%
%   N is condition C in negation normal form: connectives and, or, some,
%   all over atoms and negated atoms (`impl`, `equiv`, `,`, `;`, `\+` and
%   proc abbreviations are expanded; quantifiers take the form
%   some(V, D, C) / all(V, D, C), D `'$none'` when there is no domain).
nnf(C, _) :-
    var(C),
    !,
    instantiation_error(C).
nnf(true, true) :- !.
nnf(false, false) :- !.
nnf(and(A, B), and(NA, NB)) :- !, nnf(A, NA), nnf(B, NB).
nnf((A, B), and(NA, NB)) :- !, nnf(A, NA), nnf(B, NB).
nnf(or(A, B), or(NA, NB)) :- !, nnf(A, NA), nnf(B, NB).
nnf((A ; B), or(NA, NB)) :- !, nnf(A, NA), nnf(B, NB).
nnf(neg(C), N) :- !, nnf_neg(C, N).
nnf(\+ C, N) :- !, nnf_neg(C, N).
nnf(impl(A, B), N) :- !, nnf(or(neg(A), B), N).
nnf(equiv(A, B), N) :- !, nnf(and(impl(A, B), impl(B, A)), N).
nnf(C, N) :-
    quantified(C, Q, V, D, Body),
    !,
    nnf(Body, NB),
    N =.. [Q, V, D, NB].
nnf(C, N) :-
    proc_abbreviation(C, Body),
    !,
    nnf(Body, N).
nnf(C, C).

nnf_neg(C, _) :-
    var(C),
    !,
    instantiation_error(C).
nnf_neg(true, false) :- !.
nnf_neg(false, true) :- !.
nnf_neg(and(A, B), or(NA, NB)) :- !, nnf_neg(A, NA), nnf_neg(B, NB).
nnf_neg((A, B), or(NA, NB)) :- !, nnf_neg(A, NA), nnf_neg(B, NB).
nnf_neg(or(A, B), and(NA, NB)) :- !, nnf_neg(A, NA), nnf_neg(B, NB).
nnf_neg((A ; B), and(NA, NB)) :- !, nnf_neg(A, NA), nnf_neg(B, NB).
nnf_neg(neg(C), N) :- !, nnf(C, N).
nnf_neg(\+ C, N) :- !, nnf(C, N).
nnf_neg(impl(A, B), and(NA, NB)) :- !, nnf(A, NA), nnf_neg(B, NB).
nnf_neg(equiv(A, B), N) :- !, nnf(or(and(A, neg(B)), and(neg(A), B)), N).
nnf_neg(C, N) :-
    quantified(C, Q, V, D, Body),
    !,
    dual(Q, Q1),
    nnf_neg(Body, NB),
    N =.. [Q1, V, D, NB].
nnf_neg(C, N) :-
    proc_abbreviation(C, Body),
    !,
    nnf_neg(Body, N).
nnf_neg(C, neg(C)).

dual(some, all).
dual(all, some).

% quantified(+C, -Q, -V, -D, -Body): C is some/all over one name V with
% domain D; lists of names and (V,D) pairs are nested.
quantified(C, Q, V, D, Body) :-
    compound(C),
    compound_name_arguments(C, Q, Args),
    ( Q == some ; Q == all ),
    quantifier_args(Args, Q, V, D, Body).

quantifier_args([V, D, C], _, V, D, C) :-
    \+ is_list(V).
quantifier_args([VD, C], Q, V, D, Body) :-
    (   is_list(VD)
    ->  VD = [First|Rest],
        (   Rest == []
        ->  Inner = C
        ;   Inner =.. [Q, Rest, C]
        ),
        var_domain(First, V, D),
        Body = Inner
    ;   var_domain(VD, V, D),
        Body = C
    ).

var_domain(VD, V, D) :-
    nonvar(VD),
    VD = (V, D),
    !.
var_domain(V, V, '$none').

proc_abbreviation(C, Body) :-
    defined(proc/2),
    callable(C),
    user:proc(C, Body),
    !.

% ptrue(+N, +H): condition N (in NNF) is possibly true at H: it holds in
% some possible state. Binds its free variables, once per way it holds.
ptrue(N, H) :-
    ptrue(N, H, [], _).

% ptrue(+N, +H, +S0, -S): S0 and S are the fluent values chosen so far
% (F-V pairs): the state in which N is being made true, built as the
% fluents are met, so each fluent has one value throughout.
%
% A ground N that holds without choosing any further value commits to
% that solution: any other solution chooses more, and what follows can
% only do better with fewer choices made. This keeps all/and over many
% instances from retrying every combination of their alternatives.
ptrue(N, H, S0, S) :-
    ground(N),
    !,
    ptrue_(N, H, S0, S1),
    (   S1 == S0
    ->  !
    ;   true
    ),
    S = S1.
ptrue(N, H, S0, S) :-
    ptrue_(N, H, S0, S).

ptrue_(true, _, S, S) :- !.
ptrue_(false, _, _, _) :- !, fail.
ptrue_(and(A, B), H, S0, S) :- !, ptrue(A, H, S0, S1), ptrue(B, H, S1, S).
ptrue_(or(A, B), H, S0, S) :- !, ( ptrue(A, H, S0, S) ; ptrue(B, H, S0, S) ).
ptrue_(some(V, D, C), H, S0, S) :- !, instance_in(V, D, C, C1), ptrue(C1, H, S0, S).
ptrue_(all(V, D, C), H, S0, S) :- !, ptrue_all(V, D, C, H, S0, S).
ptrue_(neg(A), H, S0, S) :- !, ptrue_negated(A, H, S0, S).
ptrue_(A, H, S0, S) :- ptrue_atom(A, H, S0, S).

instance_in(V, D, C, C1) :-
    subv(V, X, C, C1),
    (   D == '$none'
    ->  true
    ;   domain(X, D)
    ).

% all over a domain: every instance in the same state. Without a domain:
% possible unless no instance is.
ptrue_all(V, '$none', C, H, S, S) :-
    !,
    subv(V, _, C, C1),
    \+ \+ ptrue(C1, H, S, _).
ptrue_all(V, D, C, H, S0, S) :-
    getdomain(D, L),
    foldl(ptrue_instance(V, C, H), L, S0, S).

ptrue_instance(V, C, H, X, S0, S) :-
    subv(V, X, C, C1),
    ptrue(C1, H, S0, S).

ptrue_atom(A, H, S, S) :-
    rigid(A),
    !,
    rigid_holds(A, H).
ptrue_atom(A, H, S0, S) :-
    fluent(A),
    !,
    state_value(A, true, H, S0, S).
ptrue_atom(A, H, S0, S) :-
    subf(A, G, H, S0, S),
    call_goal(G).

ptrue_negated(A, H, S, S) :-
    rigid(A),
    !,
    \+ rigid_holds(A, H).
ptrue_negated(A, H, S0, S) :-
    fluent(A),
    !,
    state_value(A, V, H, S0, S),
    V \== true.
ptrue_negated(A, H, S0, S) :-
    subf(A, G, H, S0, S),
    \+ call_goal(G).

call_goal(apply(P, Args)) :-
    !,
    must_be(list, Args),
    G =.. [call, P|Args],
    call(user:G).
call_goal(G) :-
    call(user:G).

% Conditions about the history or about knowledge itself: the same in
% every possible state.
rigid(know(_)).
rigid(kwhether(_)).
rigid(interrupts_running).
rigid(haveExecuted(_)).
rigid(findall_known(_, _, _)).

rigid_holds(know(C), H) :-
    kholds(C, H).
rigid_holds(kwhether(C), H) :-
    (   fluent(C)
    ->  ground(C),
        pvalues(C, [_], H)
    ;   known(C, H)
    ->  true
    ;   known(neg(C), H)
    ).
rigid_holds(interrupts_running, H) :-
    \+ last_action(H, stop_interrupts).
rigid_holds(haveExecuted(A), H) :-
    executed(A, H).
rigid_holds(findall_known(T, C, L), H) :-
    known_instances(T, C, H, L0),
    L = L0.

% known_instances(+T, +C, +H, -L): memoized for the history and the
% database at hand (a condition often asks for the same set twice: once
% to find a witness, once to check it is known).
known_instances(T, C, H, L) :-
    variant_sha1(T-C, Key),
    (   instances_memo(Key, H0, L0),
        H0 == H
    ->  L = L0
    ;   (   atom(T)
        ->  subv(T, X, C, C1)
        ;   X = T,
            C1 = C
        ),
        findall(X, kholds(C1, H), L),
        remember_instances(Key, H, L)
    ).

% Without rolling, histories differ at every step: keep the memo small.
remember_instances(Key, H, L) :-
    (   predicate_property(instances_memo(_, _, _), number_of_clauses(N)),
        N >= 256
    ->  retractall(instances_memo(_, _, _))
    ;   true
    ),
    assertz(instances_memo(Key, H, L)).

last_action([A|_], A0) :- !, A == A0.
last_action([], A) :- db_last(A0), A0 == A.

executed(A, H) :-
    ground(A),
    !,
    ( memberchk(A, H) -> true ; db_executed(A) -> true ).
executed(A, H) :-
    ( member(A, H) ; db_executed(A) ).

%!  subv(+Name, +X, +T, -T1) is det.
%
%   T1 is T with every occurrence of the atom Name replaced by X.
subv(Name, X, T, X) :-
    T == Name,
    !.
subv(_, _, T, T) :-
    \+ compound(T),
    !.
subv(Name, X, T, T1) :-
    compound_name_arguments(T, F, Args),
    maplist(subv(Name, X), Args, Args1),
    compound_name_arguments(T1, F, Args1).

% subf(+T, -T1, +H, +S0, -S): T1 is T with every fluent subterm replaced
% by its value in the state being built (innermost first), one solution
% per choice of values.
subf(T, T, _, S, S) :-
    var(T),
    !.
subf(T, V, H, S0, S) :-
    atom(T),
    !,
    (   fluent(T)
    ->  state_value(T, V, H, S0, S)
    ;   V = T,
        S = S0
    ).
subf(T, T1, H, S0, S) :-
    compound(T),
    !,
    compound_name_arguments(T, F, Args),
    subf_list(Args, Args1, H, S0, S1),
    compound_name_arguments(T2, F, Args1),
    (   fluent(T2)
    ->  state_value(T2, T1, H, S1, S)
    ;   T1 = T2,
        S = S1
    ).
subf(T, T, _, S, S).

subf_list([], [], _, S, S).
subf_list([T|Ts], [T1|Ts1], H, S0, S) :-
    subf(T, T1, H, S0, S1),
    subf_list(Ts, Ts1, H, S1, S).

% state_value(+F, -V, +H, +S0, -S): V is F's value in the state: the one
% chosen already, else a possible value at H, now chosen. A non-ground F
% is instantiated by its declaration first.
state_value(F, V, H, S0, S) :-
    (   ground(F)
    ->  true
    ;   declared_instance(F),
        ground(F)
    ),
    (   member(F0-V0, S0),
        F0 == F
    ->  V = V0,
        S = S0
    ;   pvalues(F, Vs, H),
        member(V, Vs),
        S = [F-V|S0]
    ).

                 /*******************************
                 *       POSSIBLE VALUES        *
                 *******************************/

%!  has_val(?F, ?V, +H) is nondet.
%
%   V is a possible value of fluent F at history H. A non-ground F is
%   first instantiated by its declaration (one solution per fluent).
has_val(F, V, H) :-
    ensure_initialized,
    (   ground(F)
    ->  true
    ;   declared_instance(F),
        ground(F)
    ),
    pvalues(F, Vs, H),
    member(V, Vs).

% pvalues(+F, -Vs, +H): Vs lists the possible values of ground fluent F
% at H, without duplicates. Values at a non-empty history are memoized for
% the fluents of cache/1, and for every fluent once the history is longer
% than memo_length/1: regressing a long history otherwise evaluates the
% same effect conditions again and again at every level below.
pvalues(F, Vs, []) :-
    !,
    db_values(F, Vs).
pvalues(F, Vs, H) :-
    memoized(F, H),
    !,
    variant_sha1(F-H, Key),
    (   cached_pv(Key, Vs0)
    ->  Vs = Vs0
    ;   regress(H, F, Vs),
        remember_values(Key, Vs)
    ).
pvalues(F, Vs, H) :-
    regress(H, F, Vs).

memoized(F, H) :-
    (   \+ no_cache,
        cached_fluent(F)
    ->  true
    ;   memo_length(N),
        longer_than(H, N)
    ).

%!  memo_length(-N) is det.
%   Histories longer than N have their fluent values memoized.
memo_length(4).

remember_values(Key, Vs) :-
    (   predicate_property(cached_pv(_, _), number_of_clauses(N)),
        N >= 200000
    ->  retractall(cached_pv(_, _))
    ;   true
    ),
    assertz(cached_pv(Key, Vs)).

regress([A|H], F, Vs) :-
    after(A, F, H, Vs).

cached_fluent(F) :-
    defined(cache/1),
    user:cache(F),
    !.

% The current database: progressed values, else the initial ones (stored
% on first use).
db_values(F, Vs) :-
    term_hash(F, Key),
    (   db_pv(Key, F0, Vs0),
        F0 == F
    ->  Vs = Vs0
    ;   initial_values(F, Vs),
        assertz(db_pv(Key, F, Vs))
    ).

% A fluent with no initial value has no possible value (the legacy
% eval_know took it so): every atom on it is impossible, so what is
% known about it holds vacuously. A domain author still learns of it:
% one warning per fluent.
initial_values(F, Vs) :-
    (   defined(initially/2)
    ->  findall(V, user:initially(F, V), Vs0)
    ;   Vs0 = []
    ),
    (   Vs0 == []
    ->  missing_value(F),
        Vs = []
    ;   list_to_set(Vs0, Vs)
    ).

missing_value(F) :-
    (   warned_missing(F)
    ->  true
    ;   assertz(warned_missing(F)),
        print_message(warning,
                      format("know: fluent ~q has no initial value (no initially/2 \c
                              for it): it has no possible value", [F]))
    ).

% after(+A, +F, +H, -Vs): Vs are the possible values of F after the
% history entry A, done at H.
after(e(S, Out), F, H, Vs) :-
    !,
    after_outcome(S, Out, F, H, Vs).
after(sim(A), F, H, Vs) :-
    !,
    after(A, F, H, Vs).
after(set(F0), F, H, Vs) :-
    !,
    ( F0 == F -> Vs = [true] ; pvalues(F, Vs, H) ).
after(unset(F0), F, H, Vs) :-
    !,
    ( F0 == F -> Vs = [false] ; pvalues(F, Vs, H) ).
after(A, F, H, Vs) :-
    caused(A, F, H, Vs).

caused(A, F, H, Vs) :-
    (   defined(causes/4)
    ->  findall(V-C, user:causes(A, F, V, C), Laws)
    ;   Laws = []
    ),
    (   Laws == []
    ->  pvalues(F, Vs, H)
    ;   findall(V, ( member(V-C, Laws), nnf(C, N), ptrue(N, H) ), Fired0),
        list_to_set(Fired0, Fired),
        (   Fired == []
        ->  pvalues(F, Vs, H)
        ;   none_may_apply(Laws, H)
        ->  pvalues(F, Old, H),
            union(Fired, Old, Vs)
        ;   Vs = Fired
        )
    ).

% In some possible state no law of the list applies.
none_may_apply(Laws, H) :-
    foldl(or_condition, Laws, false, Any),
    nnf(neg(Any), N),
    ptrue(N, H),
    !.

or_condition(_-C, Acc, or(C, Acc)).

after_outcome(S, Out, F, _, Vs) :-
    S == F,
    !,
    Vs = [Out].
after_outcome(S, Out, F, H, Vs) :-
    settled(S, Out, F, H, V),
    !,
    Vs = [V].
after_outcome(S, Out, F, H, Vs) :-
    pvalues(F, Old, H),
    exclude(rejected(S, Out, F, H), Old, Left),
    (   Left == []
    ->  Vs = Old
    ;   Left = Vs
    ).

% settled(+S, +Out, +F, +H, -V): the first settles/5 law for e(S, Out)
% and F whose condition is known at H settles F to V (the legacy
% eval_know stopped at the first too).
settled(S, Out, F, H, V) :-
    defined(settles/5),
    user:settles(S, Out, F, V0, C),
    kholds(C, H),
    ground(V0),
    !,
    V = V0.

% rejected(+S, +Out, +F, +H, +V): after e(S, Out), the possible value V
% of F is rejected by a rejects/5 law whose condition is known at H. V is
% bound before the condition is evaluated: a law such as
% rejects(smell, 1, locWumpus, Y, neg(adj(locRobot, Y))) speaks of the
% value (Y) it rejects, as the legacy eval_know read it.
rejected(S, Out, F, H, V) :-
    defined(rejects/5),
    user:rejects(S, Out, F, V, C),
    kholds(C, H),
    !.

                 /*******************************
                 *      SENSING AND ACTIONS     *
                 *******************************/

%!  handle_sensing(+A, +H, +S, -H1) is det.
%
%   H1 is H (which has A at its front) with the outcome S of sensing
%   action A recorded: `[e(A,S)|H]`.
handle_sensing(A, H, S, [e(A, S)|H]).

%!  may_sense is semidet.
%
%   The domain declares sensing actions (senses/1): without them
%   sensing/2 fails for every action.
may_sense :-
    current_predicate(user:senses/1).

%!  sensing(+A, -Outcomes) is semidet.
%
%   A is a sensing action of the domain (senses/1). Outcomes lists the
%   outcomes its settles/5 and rejects/5 clauses name (`[]` when they
%   name none).
sensing(A, Outcomes) :-
    current_predicate(user:senses/1),
    \+ \+ user:senses(A),
    !,
    findall(O, outcome_named(A, O), Os0),
    exclude(var, Os0, Os),
    sort(Os, Outcomes).

outcome_named(A, O) :-
    current_predicate(user:settles/5),
    user:settles(A, O, _, _, _).
outcome_named(A, O) :-
    current_predicate(user:rejects/5),
    user:rejects(A, O, _, _, _).

%!  sensed(+A, -S, +H) is semidet.
%
%   S is the outcome of the most recent execution of sensing action A in
%   H, or, when it was rolled past, the one kept in the database.
sensed(A, S, H) :-
    memberchk(e(A, S0), H),
    !,
    S = S0.
sensed(A, S, _) :-
    db_sensed(A, S).

%!  calc_arg(+A, -A1, +H) is semidet.
%
%   A1 is action A with every fluent in its arguments replaced by its
%   value at H. Fails when such a fluent is not known (has more than one
%   possible value): an agent does not act on a guess.
calc_arg(A, A1, H) :-
    ensure_initialized,
    (   compound(A)
    ->  compound_name_arguments(A, N, Args),
        maplist(known_subf(H), Args, Args1),
        compound_name_arguments(A1, N, Args1)
    ;   A1 = A
    ).

known_subf(H, T, T1) :-
    findall(T2, subf(T, T2, H, [], _), Ts),
    sort(Ts, [T1]).

%!  debug_snapshot(+H, -Pairs) is det.
%
%   Pairs lists `Fluent-Value` for every ground fluent instance the
%   domain declares: its value when known, else `one_of(Values)`.
debug_snapshot(H, Pairs) :-
    ensure_initialized,
    findall(F, ( declared_instance(F), ground(F) ), Fs0),
    sort(Fs0, Fs),
    maplist(snapshot_pair(H), Fs, Pairs).

snapshot_pair(H, F, F-V) :-
    pvalues(F, Vs, H),
    (   Vs = [V0]
    ->  V = V0
    ;   V = one_of(Vs)
    ).

                 /*******************************
                 *          PROGRESSION         *
                 *******************************/

%!  set_roll_policy(+Policy) is det.
%
%   Policy is `default` (the domain's roll_parameters/3, else
%   default_roll_policy/1), `off` (never roll) or `roll(L,M,N)`: may roll
%   once the history is longer than L, must once longer than M, keep the
%   last N actions (roll_policy:set_policy/2).
set_roll_policy(P) :-
    roll_policy:set_policy(know, P).

%!  roll_policy(-Policy) is det.
%
%   Policy is the policy in force: `off` or `roll(L,M,N)`.
roll_policy(P) :-
    roll_policy:policy(know, P).

%!  must_roll(+H) is semidet.
%
%   The history is longer than the policy's M: roll_db/2 must be called.
must_roll(H) :-
    roll_policy:must_roll(know, H).

%!  can_roll(+H) is semidet.
%
%   The history is longer than the policy's L: rolling is worth it when
%   there is idle time.
can_roll(H) :-
    roll_policy:can_roll(know, H).

%!  forget_executed(+A) is det.
%
%   The rolled database no longer remembers that A was executed. The
%   cycle forgets a handled request (`debug`, `pause`) this way, in case it
%   was rolled past before the program answered it: its system interrupt
%   would fire again and again.
forget_executed(A) :-
    forall(( clause(db_executed(A0), true, Ref), A0 =@= A ),
           erase(Ref)).

%!  roll_db(+H, -H1) is det.
%
%   Progress the database through all but the last N entries of H (N of
%   the policy; all of H is kept when rolling is off); H1 is those N.
roll_db(H, H1) :-
    ensure_initialized,
    (   kept_actions(know, N)
    ->  split_history(N, H, H1, Old),
        reverse(Old, Chrono),
        maplist(progress, Chrono),
        retractall(cached_pv(_, _)),
        retractall(instances_memo(_, _, _))
    ;   H1 = H
    ).


% progress(+A): the possible values of every fluent A may affect, computed
% against the database, all before any is stored.
progress(A) :-
    affected(A, Fs),
    maplist(value_after(A), Fs, Pairs),
    maplist(store_values, Pairs),
    remember(A).

value_after(A, F, F-Vs) :-
    after(A, F, [], Vs).

store_values(F-Vs) :-
    term_hash(F, Key),
    retractall(db_pv(Key, F, _)),
    assertz(db_pv(Key, F, Vs)).

% affected(+A, -Fs): the ground fluents whose values A may change.
affected(A, Fs) :-
    findall(F, affects(A, F), Fs0),
    sort(Fs0, Fs).

affects(sim(A), F) :-
    !,
    affects(A, F).
affects(set(F), F) :- !.
affects(unset(F), F) :- !.
affects(e(S, Out), F) :-
    !,
    (   fluent(S)
    ->  F = S
    ;   sensing_law(S, Out, F, C),
        law_instance(F, C)
    ).
affects(A, F) :-
    defined(causes/4),
    user:causes(A, F, _, C),
    law_instance(F, C).

sensing_law(S, Out, F, C) :-
    defined(settles/5),
    user:settles(S, Out, F, _, C).
sensing_law(S, Out, F, C) :-
    defined(rejects/5),
    user:rejects(S, Out, F, _, C).

% law_instance(?F, +C): F is ground; when the law leaves it open, C (at
% the database) or the fluent's declaration instantiates it.
law_instance(F, _) :-
    ground(F),
    !.
law_instance(F, C) :-
    nnf(C, N),
    ptrue(N, []),
    (   ground(F)
    ->  true
    ;   declared_instance(F),
        ground(F)
    ).

remember(A) :-
    retractall(db_last(_)),
    assertz(db_last(A)),
    (   A = e(S, O)
    ->  retractall(db_sensed(S, _)),
        assertz(db_sensed(S, O))
    ;   executed_before(A)
    ->  true
    ;   assertz(db_executed(A))
    ).

executed_before(A) :-
    ground(A),
    !,
    db_executed(A).
executed_before(A) :-
    db_executed(A0),
    A0 =@= A,
    !.
