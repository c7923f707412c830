% The FLUX kernel (prolog/legacy/lib/flux.pl): incomplete states with
% not_holds, not_holds_all, duplicate_free, or and cancel; knowledge
% (knows, knows_not, knows_val), update, execute and the planner, on a
% small Wumpus theory of our own written the way FLUX programs are
% (fluents with integer and atom arguments).
:- use_module('../../../prolog/legacy/lib/flux').
:- use_module('../../../prolog/legacy/lib/ecl').
:- use_module(library(clpfd)).
:- use_module(library(plunit)).

:- op(700, xfx, ::).
:- op(950, xfy, #).

                 /*******************************
                 *   A SMALL THEORY (in user)   *
                 *******************************/

:- dynamic user:performed/1, user:percepts/2.

% As system/flux.pl gives FLUX applications.
user:holds(F, Z) :- legacy_flux:holds(F, Z).

user:grid(4).

%   The first state: the Wumpus somewhere but at (1,1), nothing else known
%   but the border and that the agent is alive with its arrow.
user:wumpus_start(Z0) :-
    Z0 = [has(arrow), wumpus(WX, WY)|Z],
    user:grid(N),
    [WX, WY] :: [1..N],
    not_holds(wumpus(1, 1), Z0),
    not_holds_all(wumpus(_, _), Z),
    not_holds(pit(1, 1), Z),
    not_holds(dead, Z),
    not_holds_all(at(_, _), Z),
    not_holds_all(has(_), Z),
    M is N + 1,
    not_holds_all(pit(_, 0), Z), not_holds_all(pit(_, M), Z),
    not_holds_all(pit(0, _), Z), not_holds_all(pit(M, _), Z),
    duplicate_free(Z0).

user:near(X, Y, Kind, Felt, Z) :-
    XE #= X + 1, XW #= X - 1, YN #= Y + 1, YS #= Y - 1,
    F1 =.. [Kind, XE, Y], F2 =.. [Kind, X, YN],
    F3 =.. [Kind, XW, Y], F4 =.. [Kind, X, YS],
    (   Felt == true
    ->  or([F1, F2, F3, F4], Z)
    ;   maplist(flip_not_holds(Z), [F1, F2, F3, F4])
    ).

flip_not_holds(Z, F) :- not_holds(F, Z).

user:elementary_action(go(_, _)).
user:elementary_action(shoot).
user:compound_action(walk(_, _)).

user:state_update(Z1, go(X, Y), Z2, [Breeze, Stench]) :-
    holds(at(X0, Y0), Z1),
    update(Z1, [at(X, Y)], [at(X0, Y0)], Z2),
    user:near(X, Y, pit, Breeze, Z2),
    user:near(X, Y, wumpus, Stench, Z2).
user:state_update(Z1, shoot, Z2, [Scream]) :-
    (   Scream == true
    ->  update(Z1, [dead], [has(arrow)], Z2)
    ;   update(Z1, [], [has(arrow)], Z2)
    ).
user:state_update(Z1, walk(X, Y), Z2, []) :-
    holds(at(X0, Y0), Z1),
    update(Z1, [at(X, Y)], [at(X0, Y0)], Z2).

user:perform(A, Percepts) :-
    assertz(user:performed(A)),
    (   user:percepts(A, P) -> Percepts = P ; Percepts = [false, false] ).

user:execute_compound_action(walk(X, Y), Z1, Z2) :-
    user:state_update(Z1, walk(X, Y), Z2, []),
    assertz(user:performed(walk(X, Y))).

%   Planning: walk over the squares of a list, never twice, to (1,1).
user:plan_proc(back(Squares, Been),
               ?(at_start) # [?(next(X, Y, Squares, Been, Been1)), walk(X, Y), back(Squares, Been1)]).

user:at_start(S, Z) :- knows(at(1, 1), S, Z).

user:next(X1, Y1, Squares, Been, [[X, Y]|Been], S, Z) :-
    knows_val([X, Y], at(X, Y), S, Z),
    member([X1, Y1], Squares),
    \+ member([X1, Y1], Been),
    1 =:= abs(X1 - X) + abs(Y1 - Y).

user:plan_cost(back(_, _), Plan, Cost) :-
    length(Plan, Cost).

%   At (1,1) with the given percepts (breeze, stench).
at_entrance(Breeze, Stench, Z) :-
    user:wumpus_start(Z0),
    Z1 = [at(1, 1)|Z0],
    user:near(1, 1, pit, Breeze, Z1),
    user:near(1, 1, wumpus, Stench, Z1),
    Z = Z1.

:- begin_tests(flux_states).

test(holds_known_fluent, [nondet]) :-
    holds(b, [a, b|_]).

test(holds_adds_to_open_tail, [nondet, true(Z = [x|_])]) :-
    holds(x, Z).

test(not_holds_rejects, [nondet, fail]) :-
    not_holds(b, Z),
    Z = [a, b|_].

test(not_holds_all_with_atoms, [nondet, fail]) :-
    not_holds_all(has(_), Z),
    holds(has(gold), Z).

test(atoms_and_integers_differ, [nondet, true]) :-
    not_holds(has(arrow), Z),
    Z = [has(gold), at(1, 2)|_],
    holds(has(gold), Z).

test(duplicate_free, [nondet, fail]) :-
    duplicate_free(Z),
    Z = [f(1), f(X)|_],
    X = 1.

test(or_single_left_is_holds, [nondet, true(Known)]) :-
    or([p(1), p(2)], Z),
    not_holds(p(1), Z),
    ( knows(p(2), Z) -> Known = true ; Known = false ).

test(or_on_empty_rest, [nondet, fail]) :-
    or([p(1), p(2)], Z),
    Z = [q|T],
    T = [].

test(cancel_forgets, [nondet, true(Unknown)]) :-
    not_holds(light(on), Z0),
    cancel(light(_), Z0, Z1),
    ( \+ knows(light(on), Z1), \+ knows_not(light(on), Z1) -> Unknown = true ; Unknown = false ).

:- end_tests(flux_states).

:- begin_tests(flux_wumpus).

% No breeze at (1,1): neither neighbour has a pit.
test(no_breeze_no_pit, [nondet]) :-
    at_entrance(false, false, Z),
    knows_not(pit(1, 2), Z),
    knows_not(pit(2, 1), Z).

% A breeze at (1,1): a pit at (1,2) or (2,1), neither known.
test(breeze_unknown_pits, [nondet]) :-
    at_entrance(true, false, Z),
    \+ knows_not(pit(1, 2), Z),
    \+ knows(pit(1, 2), Z),
    \+ knows_not(pit(2, 1), Z).

% A breeze at (1,1) and no pit at (2,1): the pit is at (1,2).
test(breeze_one_left, [nondet]) :-
    at_entrance(true, false, Z),
    not_holds(pit(2, 1), Z),
    knows(pit(1, 2), Z).

% Stench at (2,1), (1,1) and (2,2) safe: the Wumpus is at (3,1).
test(stench_locates_wumpus, [nondet, true(W == [3, 1])]) :-
    at_entrance(false, false, Z1),
    update(Z1, [at(2, 1)], [at(1, 1)], Z2),
    user:near(2, 1, wumpus, true, Z2),
    not_holds(wumpus(2, 2), Z2),
    knows_val([X, Y], wumpus(X, Y), Z2),
    W = [X, Y].

% Only a stench: no value known yet.
test(stench_alone_no_value, [nondet, fail]) :-
    at_entrance(false, true, Z),
    knows_val([_, _], wumpus(_, _), Z).

test(knows_val_at, [nondet, true(P == [1, 1])]) :-
    at_entrance(false, false, Z),
    knows_val([X, Y], at(X, Y), Z),
    P = [X, Y].

test(update_moves, [nondet]) :-
    at_entrance(false, false, Z1),
    update(Z1, [at(1, 2)], [at(1, 1)], Z2),
    knows(at(1, 2), Z2),
    knows_not(at(1, 1), Z2),
    knows(has(arrow), Z2).

test(update_unknown_fluent_is_cancelled, [nondet]) :-
    at_entrance(false, false, Z1),
    update(Z1, [], [gold(2, 2)], Z2),
    knows_not(gold(2, 2), Z2),
    update(Z2, [gold(3, 3)], [], Z3),
    knows(gold(3, 3), Z3).

test(shoot_with_scream, [nondet, true(Dead-Arrow == yes-no)]) :-
    at_entrance(false, false, Z1),
    retractall(user:percepts(_, _)),
    assertz(user:percepts(shoot, [true])),
    execute(shoot, Z1, Z2),
    ( knows(dead, Z2) -> Dead = yes ; Dead = no ),
    ( knows_not(has(arrow), Z2) -> Arrow = no ; Arrow = yes ).

:- end_tests(flux_wumpus).

:- begin_tests(flux_acting).

test(execute_plan_runs_last_first, [nondet, true(Done == [go(1, 2), go(2, 2)])]) :-
    retractall(user:performed(_)),
    retractall(user:percepts(_, _)),
    at_entrance(false, false, Z1),
    execute([go(2, 2), go(1, 2)], Z1, Z2),
    findall(A, user:performed(A), Done),
    knows(at(2, 2), Z2).

test(plan_shortest, [nondet, true(Plan == [walk(1, 1), walk(1, 2)])]) :-
    at_entrance(false, false, Z0),
    update(Z0, [at(2, 2)], [at(1, 1)], Z),
    % visited squares, the long way round first
    Squares = [[2, 3], [1, 3], [1, 2], [2, 1], [1, 1]],
    with_output_to(string(_), plan(back(Squares, []), Plan, Z)).

test(plan_none, [nondet, fail]) :-
    at_entrance(false, false, Z0),
    update(Z0, [at(3, 3)], [at(1, 1)], Z),
    with_output_to(string(_), plan(back([[3, 3]], []), _, Z)).

test(knows_after_plan, [nondet]) :-
    at_entrance(false, false, Z0),
    knows(at(1, 2), [walk(1, 2)], Z0),
    knows_not(at(1, 1), [walk(1, 2)], Z0),
    knows_val([X, Y], at(X, Y), [walk(2, 2), walk(1, 2)], Z0),
    [X, Y] == [2, 2].

test(compound_action_executed, [nondet]) :-
    retractall(user:performed(_)),
    at_entrance(false, false, Z1),
    execute(walk(2, 1), Z1, Z2),
    user:performed(walk(2, 1)),
    knows(at(2, 1), Z2).

:- end_tests(flux_acting).

:- begin_tests(ecl_compat).

test(domain_list_of_vars, [nondet, true(D == 1..4)]) :-
    [X, _] :: 1..4,
    fd_dom(X, D).

test(domain_bracketed, [nondet, true(D == 2..5)]) :-
    X :: [2..5],
    fd_dom(X, D).

test(domain_union, [nondet, true(D == 1..2\/7)]) :-
    X :: [1..2, 7],
    fd_dom(X, D).

test(lib_fd_ops, [nondet]) :-
    lib(fd),
    lib(fd_search),
    lib(scattered),
    current_op(700, xfx, user:(::)).

:- end_tests(ecl_compat).
