:- module(bat,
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
            has_val/3,                % ?F, ?V, +H
            subv/4                    % +Name, +X, +T, -T1
          ]).
/** <module> Basic action theories: regression and progression

The projector of docs/language.md §1. The domain lives in module `user`
(prim_fluent/fun_fluent/rel_fluent, initially/2, causes_val/4,
causes_true/3, causes_false/3, senses/2, senses/5, forget/2, cache/1,
proc/2, roll_parameters/3); any of them may be absent.

A fluent's value at a history is found by regression: walk the history,
most recent action first, to the first action that determines the fluent;
past the end of the history, the value is that of the *current database*:
the initial situation progressed through every action rolled forward so
far. Rolling (roll_db/2) keeps the history bounded, so a step costs the
same at the 100th and the 100 000th action. What rolled actions leave
behind that conditions still need (which actions were executed, the last
sensing outcome of each sensing action, the last action) is kept in the
database too, so rolling never changes what a program does.
*/

:- use_module(projector_common, [ system_action/1, before/2, assume/4, domain/2, getdomain/2 ]).
:- use_module(roll_policy, [ kept_actions/2, split_history/4 ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).

:- dynamic
    db_val/2,             % Fluent, Value: progressed value ('$unknown' if forgotten)
    store/2,              % Name, Trie: rolled values and actions, known fluents (new_stores/0)
    db_sensed/2,          % Action, Outcome: last outcome of a rolled sensing action
    cached_val/4,         % Fluent, Length, History, Value
    defined/1,            % Name/Arity of a domain predicate that exists
    fluent_key/3,         % Name, Arity, sure|check: declared fluents (from clause heads)
    no_cache/0,           % cache/1 never succeeds
    db_general/0,         % some db_val/2 fact has a non-ground fluent
    any_fluent_key/0,     % some declaration has a variable head: test every term
    condition_form/3,     % Key, Condition, Form: how an atomic condition is evaluated
    domain_effect/4,      % made from the domain's effect axioms (effect_clauses/0)
    single_effect/1,      % Action: an action with at most one effect (single_effects/0)
    warned_missing/1,     % a fluent found without a value (warned once)
    initialized/0.

% The rolled database is part of a run's state, for the journal's
% snapshots (prolog/daemon/run_snapshot.pl); the caches are not.
:- multifile run_snapshot:state_predicate/1, run_snapshot:state_flag/1.
% The two stores are tries, not predicates: they are saved as lists
% (stores_state/1) and put back (restore_stores/1).
:- multifile run_snapshot:state_term/3.
run_snapshot:state_predicate(bat:db_val/2).
run_snapshot:state_predicate(bat:db_sensed/2).
run_snapshot:state_predicate(bat:db_general/0).
run_snapshot:state_predicate(bat:warned_missing/1).
run_snapshot:state_flag(bat_last_stop).
run_snapshot:state_flag(bat_seq).
run_snapshot:state_term(bat_stores, bat:stores_state, bat:restore_stores).

%!  default_roll_policy(-Policy) is det.
%
%   The policy used when the domain gives no roll_parameters/3 and none
%   was set: roll(0, 20, 0). The history never holds more than 20
%   actions: past 20 the database is rolled forward through all of them,
%   and whenever the agent is idle in `wait` (off the path of the event
%   that ends the wait, whose step then regresses over that event only:
%   the idle reaction's step is a fifth cheaper), so a condition regresses
%   over at most 20 actions and a step costs the same at the 100th and at
%   the 100 000th action. Rolling in batches costs less than rolling each
%   action as it comes (the database is rewritten once per batch, and
%   most steps do not touch it). Nothing a program can observe is lost: the executed
%   actions (haveExecuted/1), the last sensing outcomes (sensed/3), the
%   last action (interrupts_running) stay in the database, and search
%   paths compare history positions (projector:history_position/2).
default_roll_policy(roll(0, 20, 0)).

                 /*******************************
                 *        INITIALIZATION        *
                 *******************************/

%!  initializeDB is det.
%
%   Reset the database to the domain's initial situation: forget every
%   progressed value, the rolled-past actions and outcomes, and the cache.
%   Also records which fluent names the domain declares, so conditions
%   are scanned quickly.
initializeDB :-
    retractall(db_val(_, _)),
    new_stores,
    retractall(db_sensed(_, _)),
    set_flag(bat_last_stop, 0),
    set_flag(bat_seq, 0),
    retractall(cached_val(_, _, _, _)),
    retractall(db_general),
    retractall(warned_missing(_)),
    index_domain,
    index_fluents,
    effect_clauses,                     % after index_fluents: compiling needs it
    roll_policy:update_policy(bat),
    retractall(condition_form(_, _, _)),
    set_flag(bat_forms, 0),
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

% The domain predicates this module reads, looked up once: the domain is
% loaded before initializeDB/0 is called.
domain_predicates([ prim_fluent/1, fun_fluent/1, rel_fluent/1, initially/2,
                    causes_val/4, causes_true/3, causes_false/3,
                    senses/2, senses/5, forget/2, cache/1, proc/2 ]).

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
    current_predicate(user:Decl/1),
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

                 /*******************************
                 *          CONDITIONS          *
                 *******************************/

%!  eval(+Cond, +H, ?Bool) is nondet.
%
%   Cond has truth value Bool (`true` or `false`) at history H. Cond is a
%   condition of docs/language.md §1: connectives, some/all, kwhether/know,
%   interrupts_running, haveExecuted/1, proc abbreviations, relational
%   fluents, or any Prolog goal with fluents as subterms. `true` may bind
%   variables of Cond (one solution per binding).
eval(C, H, B) :-
    ensure_initialized,
    (   B == true
    ->  holds(C, H)
    ;   B == false
    ->  \+ holds(C, H)
    ;   var(B)
    ->  ( holds(C, H) -> B = true ; B = false )
    ;   must_be(boolean, B)
    ).

%!  possibly(+Cond, +H) is nondet.
%
%   Cond holds at H in some state the projector takes as possible. A
%   basic action theory knows the state: Cond is true (closed world), as
%   eval(Cond, H, true). The legacy holds/2 of evalbat.
possibly(C, H) :-
    eval(C, H, true).

holds(C, _) :-
    var(C),
    !,
    instantiation_error(C).
holds(true, _) :- !.
holds(false, _) :- !, fail.
holds(and(C1, C2), H) :- !, holds(C1, H), holds(C2, H).
holds((C1, C2), H) :- !, holds(C1, H), holds(C2, H).
holds(or(C1, C2), H) :- !, ( holds(C1, H) ; holds(C2, H) ).
holds((C1 ; C2), H) :- !, ( holds(C1, H) ; holds(C2, H) ).
holds(neg(C), H) :- !, \+ holds(C, H).
holds(\+ C, H) :- !, \+ holds(C, H).
holds(impl(C1, C2), H) :- !, holds(or(neg(C1), C2), H).
holds(equiv(C1, C2), H) :- !, holds(and(impl(C1, C2), impl(C2, C1)), H).
holds(some(V, D, C), H) :- !, holds(some((V, D), C), H).
holds(some(VD, C), H) :- !, some_in(VD, C, H).
holds(all(V, D, C), H) :- !, holds(all((V, D), C), H).
holds(all(VD, C), H) :- !, \+ holds(some(VD, neg(C)), H).
holds(kwhether(C), H) :- !, known(C, H).
holds(know(C), H) :- !, known(C, H), holds(C, H).
holds(interrupts_running, H) :- !, \+ last_action(H, stop_interrupts).
holds(haveExecuted(A), H) :- !, executed(A, H).
holds(C, H) :- holds_atomic(C, H).

% An atomic condition is a relational fluent, a proc abbreviation or a
% Prolog goal; which one, and where the goal's fluents are, is worked out
% once per form of condition (form/2) and kept.
holds_atomic(C, H) :-
    form(C, Form),
    holds_form(Form, H).

holds_form(fluent(F), H) :-
    fluent_value(F, true, H).
holds_form(proc(Body), H) :-
    holds(Body, H).
holds_form(goal(Steps, G), H) :-
    run_steps(Steps, H),
    call(user:G).

form(C, Form) :-
    (   ground(C)
    ->  term_hash(C, Key)
    ;   term_attvars(C, [])
    ->  variant_hash(C, Key)          % a key only: =@= decides
    ;   Key = none                      % constrained variables: not kept
    ),
    (   Key == none
    ->  new_form(C, Form)
    ;   condition_form(Key, C0, Form0),
        C0 =@= C
    ->  C0 = C,
        Form = Form0
    ;   new_form(C, Form),
        remember_form(Key, C, Form)
    ).

% Conditions built from ever new values (counters, times) must not fill
% memory: the table is emptied when it grows large.
remember_form(Key, C, Form) :-
    get_flag(bat_forms, N),
    (   N >= 50000
    ->  retractall(condition_form(_, _, _)),
        set_flag(bat_forms, 0)
    ;   N1 is N + 1,
        set_flag(bat_forms, N1)
    ),
    assertz(condition_form(Key, C, Form)).

new_form(C, fluent(C)) :-
    fluent(C),
    !.
new_form(C, proc(Body)) :-
    proc_abbreviation(C, Body),
    !.
new_form(C, goal(Steps, G)) :-
    phrase(goal_steps(C, G), Steps).

% goal_steps(+T, -T1)//: T1 is T with each subterm that may be a fluent
% replaced by a variable the steps bind at evaluation time (innermost
% first, left to right, as subf/3 does).
goal_steps(T, T) -->
    { \+ callable(T) },
    !.
goal_steps(T, V) -->
    { atom(T) },
    !,
    term_step(T, V).
goal_steps(T, V) -->
    { compound_name_arguments(T, F, Args) },
    args_steps(Args, Args1),
    { compound_name_arguments(T1, F, Args1) },
    term_step(T1, V).

% A ground term is a fluent or not whatever the history: decided now.
term_step(T, V) -->
    (   { ground(T) }
    ->  (   { fluent(T) }
        ->  [fluent(T, V)]
        ;   { V = T }
        )
    ;   { may_be_fluent(T) }
    ->  [value(T, V)]
    ;   { V = T }
    ).

args_steps([], []) --> [].
args_steps([A|As], [A1|As1]) -->
    goal_steps(A, A1),
    args_steps(As, As1).

may_be_fluent(T) :-
    functor(T, N, A),
    (   fluent_key(N, A, _)
    ->  true
    ;   any_fluent_key
    ).

run_steps([], _).
run_steps([fluent(T, V)|Steps], H) :-
    fluent_value(T, V, H),
    run_steps(Steps, H).
run_steps([value(T, V)|Steps], H) :-
    (   fluent(T)
    ->  fluent_value(T, V, H)
    ;   V = T
    ),
    run_steps(Steps, H).

% some((V,D),C) or some([(V1,D1),...],C); plain names (no domain) are
% left to the first goal that binds them.
some_in([], C, H) :- !, holds(C, H).
some_in([VD|VDs], C, H) :- !, some_one(VD, some_in(VDs, C), C1), holds_some(C1, H).
some_in(VD, C, H) :- some_one(VD, C, C1), holds_some(C1, H).

some_one((V, D), C, C1-X-D) :- !, subv(V, X, C, C1).
some_one(V, C, C1-_-none) :- subv(V, _, C, C1).

holds_some(some_in(VDs, C)-X-D, H) :- !, in_domain(X, D), some_in(VDs, C, H).
holds_some(C-X-D, H) :- in_domain(X, D), holds(C, H).

in_domain(_, none) :- !.
in_domain(X, D) :- domain(X, D).

proc_abbreviation(C, Body) :-
    defined(proc/2),
    callable(C),
    user:proc(C, Body),
    !.

last_action([A|_], A0) :- !, A == A0.
last_action([], stop_interrupts) :- get_flag(bat_last_stop, 1).

executed(A, H) :-
    ground(A),
    !,
    (   memberchk(A, H)
    ->  true
    ;   store(executed, T),
        trie_lookup(T, A, _)
    ->  true
    ).
executed(A, H) :-
    (   member(A, H)
    ;   rolled_executed(A)
    ).

% The rolled-past actions that unify with A, most recently executed first
% (as a full history would give them).
rolled_executed(A) :-
    store(executed, T),
    findall(S-A, trie_gen(T, A, S), Pairs),
    sort(1, @>=, Pairs, Newest),
    member(_-A, Newest).

% kwhether: every fluent of C has a known value at H.
known(C, H) :-
    fluent(C),
    !,
    has_val(C, V, H),
    V \== '$unknown'.
known(C, H) :-
    term_fluents(C, Fs),
    forall(member(F, Fs), known(F, H)).

term_fluents(T, Fs) :-
    phrase(fluents_in(T), Fs).

fluents_in(T) --> { var(T) }, !.
fluents_in(T) --> { fluent(T) }, !, [T].
fluents_in(T) --> { compound(T), !, T =.. [_|Args] }, !, fluents_list(Args).
fluents_in(_) --> [].

fluents_list([]) --> [].
fluents_list([T|Ts]) --> fluents_in(T), fluents_list(Ts).

%!  subv(+Name, +X, +T, -T1) is det.
%
%   T1 is T with every occurrence of Name (an atom, or a list of them)
%   replaced by X (a list of the same length for a list of names). A
%   plain structural replace: legacy programs name variables with atoms.
subv(Names, Xs, T, T1) :-
    is_list(Names),
    !,
    foldl(subv1, Names, Xs, T, T1).
subv(Name, X, T, T1) :-
    subv1(Name, X, T, T1).

subv1(Name, X, T0, T) :-
    subst(T0, Name, X, T).

subst(T, Name, X, X) :-
    T == Name,
    !.
subst(T, _, _, T) :-
    \+ compound(T),
    !.
subst(T, Name, X, T1) :-
    compound_name_arguments(T, F, Args),
    subst_list(Args, Name, X, Args1),
    compound_name_arguments(T1, F, Args1).

subst_list([], _, _, []).
subst_list([A|As], Name, X, [A1|As1]) :-
    subst(A, Name, X, A1),
    subst_list(As, Name, X, As1).

% subf(+T, -T1, +H): T1 is T with every fluent subterm replaced by its
% value at H (innermost first: light(floor) is light(3) first).
subf(T, T, _) :-
    var(T),
    !.
subf(T, T, _) :-
    number(T),
    !.
subf(T, V, H) :-
    atom(T),
    !,
    ( fluent(T) -> fluent_value(T, V, H) ; V = T ).
subf(T, T1, H) :-
    compound(T),
    !,
    compound_name_arguments(T, F, Args),
    subf_list(Args, Args1, H),
    compound_name_arguments(T2, F, Args1),
    ( fluent(T2) -> fluent_value(T2, T1, H) ; T1 = T2 ).
subf(T, T, _).

subf_list([], [], _).
subf_list([T|Ts], [T1|Ts1], H) :-
    subf(T, T1, H),
    subf_list(Ts, Ts1, H).

% A ground fluent with no value at all (no initial value and no action
% that set it) has none: the condition is false, as both legacy
% evaluators took it (closed world). A domain author still learns of it:
% one warning per fluent (missing_value/1). An unknown value (forgotten)
% makes the condition false too.
fluent_value(F, V, H) :-
    ground(F),
    !,
    (   (   H == []                     % what value/3 gives, without the cache
        ->  (   \+ db_general,         % stored_value/2, inline
                store(values, T),
                trie_lookup(T, F, _-V1)
            ->  V0 = V1
            ;   db_value(F, V0)
            )
        ;   value(F, V0, H)
        )
    ->  V0 \== '$unknown',
        V = V0
    ;   missing_value(F),
        fail
    ).
fluent_value(F, V, H) :-
    has_val(F, V, H),
    V \== '$unknown'.

% missing_value(+F): warn, once per fluent and run, that F has no value.
missing_value(F) :-
    (   warned_missing(F)
    ->  true
    ;   assertz(warned_missing(F)),
        print_message(warning,
                      format("bat: fluent ~q has no value (no initially/2 for it): \c
                              taken as false", [F]))
    ).

% fluent(+T): T is a fluent of the domain (without binding T).
fluent(T) :-
    callable(T),
    functor(T, N, A),
    (   fluent_key(N, A, Kind)
    ->  ( Kind == sure -> true ; checked_fluent(T) )
    ;   any_fluent_key,
        checked_fluent(T)
    ).

% A declaration with a body (prim_fluent(counter(I)) :- between(1, 10, I))
% is asked once per ground term, the answer kept in the `fluents` store
% until initializeDB/0, as the condition forms keep it (form/2); emptied
% when it grows large, for terms made of ever new values.
checked_fluent(T) :-
    ground(T),
    !,
    store(fluents, S),
    (   trie_lookup(S, T, Known)
    ->  Known == true
    ;   (   \+ \+ declared_fluent(T)
        ->  Known = true
        ;   Known = false
        ),
        remember_fluent(S, T, Known),
        Known == true
    ).
checked_fluent(T) :-
    \+ \+ declared_fluent(T).

remember_fluent(S, T, Known) :-
    flag(bat_fluents, N, N + 1),
    (   N >= 50000
    ->  set_flag(bat_fluents, 0),
        new_store(fluents)
    ;   trie_insert(S, T, Known)
    ).

declared_fluent(T) :-
    (   defined(fun_fluent/1), user:fun_fluent(T)
    ->  true
    ;   defined(rel_fluent/1), user:rel_fluent(T)
    ->  true
    ;   defined(prim_fluent/1), user:prim_fluent(T)
    ).

                 /*******************************
                 *           VALUES             *
                 *******************************/

%!  has_val(?F, ?V, +H) is nondet.
%
%   Fluent F has value V at history H (`'$unknown'` once forgotten). A
%   non-ground F is first instantiated by its declaration (one solution
%   per fluent).
has_val(F, V, H) :-
    ground(F),
    !,
    ensure_initialized,
    value(F, V, H).
has_val(F, V, H) :-
    ensure_initialized,
    declared_instance(F),
    value(F, V, H).

declared_instance(F) :-
    member(Decl, [fun_fluent, rel_fluent, prim_fluent]),
    defined(Decl/1),
    G =.. [Decl, F],
    call(user:G).

value(F, V, H) :-
    no_cache,
    !,
    regress(H, F, V).
value(F, V, H) :-
    cached_fluent(F),
    !,
    length(H, N),
    cached_value(F, V, N, H).
value(F, V, H) :-
    regress(H, F, V).

% regress(+H, ?F, -V): walk H to the first action that determines F.
regress([], F, V) :-
    db_value(F, V).
regress([A|H], F, V) :-
    (   effect(A, F, V0, H)
    ->  V = V0
    ;   regress(H, F, V)
    ).

db_value(F, V) :-
    (   stored_value(F, V0)
    ->  V = V0
    ;   defined(initially/2),
        user:initially(F, V0)
    ->  V = V0
    ).

% The progressed value of F. Values of ground fluents are kept in a trie
% (the `values` store: found and replaced in one call each, where a
% retract and an assert cost many times more); once a non-ground fluent
% has a value (db_general), every value is in db_val/2, newest first. A
% value in the store is Seq-Value, Seq telling the newest value of the
% instances of a non-ground F.
stored_value(F, V) :-
    (   db_general
    ->  db_val(F, V)
    ;   store(values, T),
        (   ground(F)
        ->  trie_lookup(T, F, _-V)
        ;   newest_stored(T, F, V)
        )
    ).

newest_stored(T, F, V) :-
    findall(S-(F-V), trie_gen(T, F, S-V), Pairs),
    max_member(Newest, Pairs),
    Newest = _-(F-V).

cached_fluent(F) :-
    defined(cache/1),
    user:cache(F),
    !.

% cached_value(+F, -V, +N, +H): like regress/3, but stops at a suffix of H
% whose value is cached, and caches the value at H.
cached_value(F, V, N, H) :-
    cached_val(F, N, H0, V0),
    H0 == H,
    !,
    V = V0.
cached_value(F, V, N, H) :-
    cached_step(H, N, F, V),
    assertz(cached_val(F, N, H, V)).

cached_step([], _, F, V) :-
    db_value(F, V).
cached_step([A|H], N, F, V) :-
    (   effect(A, F, V0, H)
    ->  V = V0
    ;   N1 is N - 1,
        cached_value(F, V, N1, H)
    ).

% effect(+A, ?F, -V, +H): A, done at H, sets F to V.
effect(e(A, S), F, V, H) :-
    !,
    sensing_effect(A, S, F, V, H),
    !.
effect(sim(A), F, V, H) :-
    !,
    effect(A, F, V, H).
effect(set(F), F, true, _) :- !.
effect(unset(F), F, false, _) :- !.
effect(A, F, V, H) :-
    domain_effect(A, F, V, H),
    !.

% effect_any(+A, ?F, -V, +H): every effect of A (for progression).
effect_any(e(A, S), F, V, H) :-
    !,
    sensing_effect(A, S, F, V, H).
effect_any(sim(A), F, V, H) :-
    !,
    effect_any(A, F, V, H).
effect_any(set(F), F, true, _) :- !.
effect_any(unset(F), F, false, _) :- !.
effect_any(A, F, V, H) :-
    domain_effect(A, F, V, H).

sensing_effect(A, S, F, S, _) :-
    defined(senses/2),
    user:senses(A, F).
sensing_effect(A, S, F, V, H) :-
    defined(senses/5),
    user:senses(A, S, F, V, C),
    holds(C, H).
sensing_effect(F, V, F, V, _) :-        % assume/4
    fluent(F).

% domain_effect(+A, ?F, -V, +H): A sets F to V by the domain's effect
% axioms. Its clauses are made by initializeDB/0 (effect_clauses/0). An
% axiom predicate made of facts only, and not dynamic, gets one clause per
% fact, its condition compiled (compile_condition/3): the action is in the
% clause head, so a regression passes an action that does not affect the
% fluent with one failed head unification, and evaluating the condition
% looks up no form. Any other axiom predicate gets one clause that asks it
% at each call (effect_clause/2). The clauses come in the order of the
% axioms either way.
effect_clauses :-
    retractall(domain_effect(_, _, _, _)),
    forall(( effect_clause(PI, Generic), defined(PI) ),
           axiom_clauses(PI, Generic)),
    single_effects.

effect_clause(causes_val/4,
              (domain_effect(A, F, V, H) :- user:causes_val(A, F, V, C), holds(C, H))).
effect_clause(causes_true/3,
              (domain_effect(A, F, true, H) :- user:causes_true(A, F, C), holds(C, H))).
effect_clause(causes_false/3,
              (domain_effect(A, F, false, H) :- user:causes_false(A, F, C), holds(C, H))).
effect_clause(forget/2,
              (domain_effect(A, F, '$unknown', _) :- user:forget(A, F))).

% single_effect(Action): a ground action Name/Arity has at most one
% effect, from one compiled domain_effect/4 clause whose fluent is given
% by the action: its first solution is all effects/2 would keep, and
% progress/3 takes it without collecting. Not for the actions effect_any/4
% treats itself.
single_effects :-
    retractall(single_effect(_)),
    findall(N/A, ( clause(domain_effect(Act, _, _, _), _), nonvar(Act), functor(Act, N, A) ), NAs0),
    sort(NAs0, NAs),
    forall(( member(N/A, NAs), single_effect_action(N, A) ),
           ( functor(Act, N, A), assertz(single_effect(Act)) )).

single_effect_action(N, A) :-
    \+ memberchk(N/A, [e/2, sim/1, set/1, unset/1]),
    functor(Act, N, A),
    findall(Act-F-Body, clause(domain_effect(Act, F, _, _), Body), [Act0-F0-Body0]),
    Body0 \= (_:causes_val(_, _, _, _), _),
    Body0 \= (_:causes_true(_, _, _), _),
    Body0 \= (_:causes_false(_, _, _), _),
    Body0 \= _:forget(_, _),
    term_variables(Act0, AVs),
    term_variables(F0, FVs),
    forall(member(V, FVs), ( member(AV, AVs), AV == V )).

axiom_clauses(PI, Generic) :-
    (   facts_only(PI)
    ->  forall(axiom_clause(PI, Clause), assertz(Clause))
    ;   assertz(Generic)
    ).

% A dynamic predicate may change while the program runs: it is asked at
% each call.
facts_only(Name/Arity) :-
    functor(Head, Name, Arity),
    \+ predicate_property(user:Head, dynamic),
    catch(forall(clause(user:Head, Body), Body == true), error(_, _), fail).

axiom_clause(causes_val/4, (domain_effect(A, F, V, H) :- Body)) :-
    clause(user:causes_val(A, F, V, C), true),
    compile_condition(C, H, Body).
axiom_clause(causes_true/3, (domain_effect(A, F, true, H) :- Body)) :-
    clause(user:causes_true(A, F, C), true),
    compile_condition(C, H, Body).
axiom_clause(causes_false/3, (domain_effect(A, F, false, H) :- Body)) :-
    clause(user:causes_false(A, F, C), true),
    compile_condition(C, H, Body).
axiom_clause(forget/2, domain_effect(A, F, '$unknown', _)) :-
    clause(user:forget(A, F), true).

% compile_condition(+C, ?H, -Goal): Goal does what holds(C, H) does, for
% any instance of C the axiom's head may make at run time. Conjunctions
% and `true` are unfolded; an atomic condition whose kind does not depend
% on the instance (no fluent and no proc abbreviation has its name and
% arity, no control construct) becomes its steps and the goal, as
% goal_steps//2 makes them for an instance where each variable of C is
% still unbound or bound to what cannot be a fluent (a number): Goal
% tests that first (inline type tests), and calls holds/2 otherwise;
% anything else is left to holds/2.
compile_condition(C, H, holds(C, H)) :-
    var(C),
    !.
compile_condition(true, _, true) :- !.
compile_condition(and(C1, C2), H, (G1, G2)) :- !,
    compile_condition(C1, H, G1),
    compile_condition(C2, H, G2).
compile_condition((C1, C2), H, (G1, G2)) :- !,
    compile_condition(C1, H, G1),
    compile_condition(C2, H, G2).
compile_condition(C, H, Goal) :-
    fixed_goal(C),
    !,
    phrase(compiled_steps(C, C1, H), Steps),
    append(Steps, [user:C1], Goals),
    list_conj(Goals, Compiled),
    term_variables(C, Vars),
    plain_tests(Vars, Tests),
    (   Tests == true
    ->  Goal = Compiled
    ;   Goal = ( Tests -> Compiled ; holds(C, H) )
    ).
compile_condition(C, H, holds(C, H)).

fixed_goal(C) :-
    callable(C),
    functor(C, N, A),
    \+ holds_construct(N, A),
    \+ control(N, A),
    \+ fluent_key(N, A, _),
    \+ any_fluent_key,
    \+ maybe_proc(C).

% The conditions holds/2 treats itself (its clauses before holds_atomic/2).
holds_construct(true, 0).
holds_construct(false, 0).
holds_construct(and, 2).
holds_construct(',', 2).
holds_construct(or, 2).
holds_construct(;, 2).
holds_construct(neg, 1).
holds_construct(\+, 1).
holds_construct(impl, 2).
holds_construct(equiv, 2).
holds_construct(some, 3).
holds_construct(some, 2).
holds_construct(all, 3).
holds_construct(all, 2).
holds_construct(kwhether, 1).
holds_construct(know, 1).
holds_construct(interrupts_running, 0).
holds_construct(haveExecuted, 1).

% Called inside a clause body they would act on it, not on a goal.
control(!, 0).
control(->, 2).
control(*->, 2).
control(:, 2).
control('|', 2).

maybe_proc(C) :-
    defined(proc/2),
    (   predicate_property(user:proc(_, _), dynamic)
    ->  true
    ;   catch(\+ \+ clause(user:proc(C, _), _), error(_, _), true)
    ).

plain_tests([], true).
plain_tests([V], ( var(V) -> true ; \+ callable(V) )) :- !.
plain_tests([V|Vs], (( var(V) -> true ; \+ callable(V) ), Tests)) :-
    plain_tests(Vs, Tests).

list_conj([G], G) :- !.
list_conj([G|Gs], (G, C)) :-
    list_conj(Gs, C).

% compiled_steps(+T, -T1, ?H)//: as goal_steps//2, the steps as goals; a
% variable is left as it is (see compile_condition/3).
compiled_steps(T, T, _) -->
    { var(T) },
    !.
compiled_steps(T, T, _) -->
    { \+ callable(T) },
    !.
compiled_steps(T, V, H) -->
    { atom(T) },
    !,
    compiled_term_step(T, V, H).
compiled_steps(T, V, H) -->
    { compound_name_arguments(T, F, Args) },
    compiled_args(Args, Args1, H),
    { compound_name_arguments(T1, F, Args1) },
    compiled_term_step(T1, V, H).

compiled_args([], [], _) --> [].
compiled_args([A|As], [A1|As1], H) -->
    compiled_steps(A, A1, H),
    compiled_args(As, As1, H).

compiled_term_step(T, V, H) -->
    (   { ground(T) }
    ->  (   { fluent(T) }
        ->  [fluent_value(T, V, H)]
        ;   { V = T }
        )
    ;   { functor(T, N, A), fluent_key(N, A, sure) }
    ->  [fluent_value(T, V, H)]       % fluent(T) whatever T's arguments
    ;   { may_be_fluent(T) }
    ->  [checked_value_step(T, V, H)]
    ;   { V = T }
    ).

% A step of a compiled condition: run_steps/2's value(T, V) where fluent(T)
% comes down to checked_fluent(T).
checked_value_step(T, V, H) :-
    (   checked_fluent(T)
    ->  fluent_value(T, V, H)
    ;   V = T
    ).

                 /*******************************
                 *      SENSING AND ACTIONS     *
                 *******************************/

%!  handle_sensing(+A, +H, +S, -H1) is det.
%
%   H1 is H (which has A at its front) with the outcome S of sensing
%   action A recorded: `[e(A,S)|H]`.
handle_sensing(A, H, S, [e(A, S)|H]).

%!  sensing(+A, -Outcomes) is semidet.
%
%   A is a sensing action of the domain (senses/2 or senses/5). Outcomes
%   lists the outcomes senses/5 names, `[true,false]` for a sensed
%   relational fluent, and is `[]` when the domain does not say.
sensing(A, Outcomes) :-
    current_predicate(user:senses/5),
    \+ \+ user:senses(A, _, _, _, _),
    !,
    findall(O, user:senses(A, O, _, _, _), Os),
    sort(Os, Outcomes).
sensing(A, Outcomes) :-
    current_predicate(user:senses/2),
    user:senses(A, F),
    !,
    (   current_predicate(user:rel_fluent/1), user:rel_fluent(F)
    ->  Outcomes = [true, false]
    ;   Outcomes = []
    ).

%!  may_sense is semidet.
%
%   The domain declares sensing actions (senses/5 or senses/2): without
%   them sensing/2 fails for every action.
may_sense :-
    (   current_predicate(user:senses/5)
    ;   current_predicate(user:senses/2)
    ),
    !.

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

%!  calc_arg(+A, -A1, +H) is nondet.
%
%   A1 is action A with every argument that is (or contains) a fluent
%   replaced by its value at H.
calc_arg(A, A1, H) :-
    ensure_initialized,
    (   compound(A)
    ->  compound_name_arguments(A, N, Args),
        subf_list(Args, Args1, H),
        compound_name_arguments(A1, N, Args1)
    ;   A1 = A
    ).

%!  debug_snapshot(+H, -Pairs) is det.
%
%   Pairs lists `Fluent-Value` for every ground fluent instance the
%   domain declares, with its value at H (`unknown` when it has none).
debug_snapshot(H, Pairs) :-
    ensure_initialized,
    findall(F, (declared_instance(F), ground(F)), Fs0),
    sort(Fs0, Fs),
    maplist(snapshot_pair(H), Fs, Pairs).

snapshot_pair(H, F, F-V) :-
    (   has_val(F, V0, H), V0 \== '$unknown'
    ->  V = V0
    ;   V = unknown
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
    roll_policy:set_policy(bat, P).

%!  roll_policy(-Policy) is det.
%
%   Policy is the policy in force: `off` or `roll(L,M,N)`.
roll_policy(P) :-
    roll_policy:policy(bat, P).

%!  must_roll(+H) is semidet.
%
%   The history is longer than the policy's M: roll_db/2 must be called.
must_roll(H) :-
    roll_policy:must_roll(bat, H).

%!  can_roll(+H) is semidet.
%
%   The history is longer than the policy's L: rolling is worth it when
%   there is idle time.
can_roll(H) :-
    roll_policy:can_roll(bat, H).

%!  roll_db(+H, -H1) is det.
%
%   Progress the database through all but the last N actions of H (N of
%   the policy; all of H is kept when rolling is off); H1 is those N.
roll_db(H, H1) :-
    ensure_initialized,
    (   kept_actions(bat, N)
    ->  split_history(N, H, H1, Old),
        reverse(Old, Chrono),
        get_flag(bat_seq, S0),
        (   no_cache
        ->  Cache = none
        ;   Cache = cache
        ),
        progress_all(Chrono, Cache, S0, S),
        set_flag(bat_seq, S),
        clear_cache
    ;   H1 = H
    ).

% S0 and S number the changes to the stores (the sequence numbers of
% store_effect/2 and remember_executed/2), counted here rather than in a
% flag: a flag update costs more than a store update.
progress_all([], _, S, S).
progress_all([A|As], Cache, S0, S) :-
    progress(A, Cache, S0, S1),
    progress_all(As, Cache, S1, S).

% progress(+A, +Cache, +S0, -S): apply A to the database; each effect is
% computed in the database the previous actions produced, all before any
% is stored. Cache is `cache` when cached values must be cleared.
progress(A, Cache, S0, S) :-
    (   Cache == cache
    ->  clear_cache
    ;   true
    ),
    (   ground(A),
        single_effect(A)
    ->  (   domain_effect(A, F, V, [])
        ->  (   \+ db_general,             % store_effect/2, inline: F is ground
                ground(V)
            ->  store(values, T),
                trie_update(T, F, S0-V)
            ;   store_effect(F-V, S0)
            ),
            S1 is S0 + 1
        ;   S1 = S0
        )
    ;   effects(A, Effects),
        store_effects(Effects, S0, S1)
    ),
    remember(A, S1),
    S is S1 + 1.

% effects(+A, -Effects): the F-V effects of A in the database, as
% findall/3 would list them, the first per fluent. Collected in a term
% changed in place: findall/3 costs more than the rest of an action.
effects(A, Effects) :-
    Acc = effects([]),
    (   effect_any(A, F, V, []),
        arg(1, Acc, Es),
        nb_setarg(1, Acc, [F-V|Es]),
        fail
    ;   arg(1, Acc, Rev)
    ),
    (   Rev = [_]
    ->  Effects = Rev
    ;   reverse(Rev, Effects0),
        first_per_fluent(Effects0, Effects)
    ).

% Cached values are values at histories over the database: stale once the
% database changes.
clear_cache :-
    (   no_cache
    ->  true
    ;   retractall(cached_val(_, _, _, _))
    ).

store_effects([], S, S).
store_effects([E|Es], S0, S) :-
    store_effect(E, S0),
    S1 is S0 + 1,
    store_effects(Es, S1, S).

first_per_fluent([], []).
first_per_fluent([F-V|Es], [F-V|Fs]) :-
    exclude(same_fluent(F), Es, Es1),
    first_per_fluent(Es1, Fs).

same_fluent(F, F1-_) :-
    F1 =@= F.

% A newer value for F replaces the stored values of F's instances; the
% newest value comes first.
store_effect(F-V, S) :-
    ground(F),
    \+ db_general,
    !,
    store(values, T),
    (   ground(V)
    ->  trie_update(T, F, S-V)
    ;   copy_term_nat(V, V1),           % as assert: no attributes
        trie_update(T, F, S-V1)
    ).
store_effect(F-V, _) :-
    (   ground(F)
    ->  true
    ;   db_general
    ->  true
    ;   % From now on every value is in db_val/2, where the newest of the
        % values a fluent may take is found first.
        store(values, T),
        findall(S-(F0-V0), trie_gen(T, F0, S-V0), Pairs),
        sort(1, @>=, Pairs, Newest),
        forall(member(_-(F0-V0), Newest), assertz(db_val(F0, V0))),
        new_store(values),
        assertz(db_general)
    ),
    copy_term(F, Candidate),
    forall(( clause(db_val(Candidate, _), true, Ref),
             clause(db_val(Stored, _), true, Ref),
             subsumes_term(F, Stored) ),
           erase(Ref)),
    asserta(db_val(F, V)).

remember(A, S) :-
    (   A == stop_interrupts
    ->  set_flag(bat_last_stop, 1)
    ;   set_flag(bat_last_stop, 0)
    ),
    (   A = e(Sensing, O)
    ->  retractall(db_sensed(Sensing, _)),
        assertz(db_sensed(Sensing, O))
    ;   true
    ),
    (   ground(A)                       % remember_executed/2, inline
    ->  store(executed, T),
        trie_update(T, A, S)
    ;   remember_executed(A, S)
    ).

%!  forget_executed(+A) is det.
%
%   The rolled database no longer remembers that A was executed. The
%   cycle forgets a handled request (`debug`, `pause`) this way, in case it
%   was rolled past before the program answered it: its system interrupt
%   would fire again and again.
forget_executed(A) :-
    ensure_initialized,
    store(executed, T),
    store_key(A, Key),
    (   trie_delete(T, Key, _)          % the variant of A
    ->  true
    ;   true
    ).

% The rolled-past actions are kept once each (the `executed` store, a trie
% keyed by the action, a variant of it for a non-ground one), with the
% sequence number of their last execution, so that haveExecuted/1 finds
% them in the order a full history would (rolled_executed/1).
remember_executed(A, S) :-
    store(executed, T),
    (   ground(A)
    ->  trie_update(T, A, S)
    ;   store_key(A, Key),
        trie_update(T, Key, S)
    ).

% A trie takes no attributed variable: a key loses them, as an asserted
% clause does.
store_key(A, Key) :-
    (   ground(A)
    ->  Key = A
    ;   copy_term_nat(A, Key)
    ).

                 /*******************************
                 *            STORES            *
                 *******************************/

% new_stores: empty stores for a new run. A store is a trie held in a
% fact (store/2); a trie is destroyed when it is replaced, so that a long
% run's old stores do not wait for garbage collection.
new_stores :-
    new_store(values),
    new_store(executed),
    new_store(fluents),
    set_flag(bat_fluents, 0).

new_store(Name) :-
    (   retract(store(Name, Old))
    ->  trie_destroy(Old)
    ;   true
    ),
    trie_new(T),
    assertz(store(Name, T)).

%   stores_state(-State) is det.
%
%   State is the content of the stores, as a term that text can hold (for
%   the journal's snapshots: run_snapshot:state_term/3).
stores_state(stores(Values, Executed)) :-
    ensure_initialized,
    store_list(values, Values),
    store_list(executed, Executed).

store_list(Name, List) :-
    store(Name, T),
    findall(K-V, trie_gen(T, K, V), List0),
    msort(List0, List).

%   restore_stores(+State) is det.
%
%   Put back the stores saved as State (stores_state/1), after
%   initializeDB/0.
restore_stores(stores(Values, Executed)) :-
    ensure_initialized,
    new_stores,
    fill_store(values, Values),
    fill_store(executed, Executed).

fill_store(Name, List) :-
    store(Name, T),
    forall(member(K-V, List), trie_update(T, K, V)).
