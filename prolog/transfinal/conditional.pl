/*  Conditional planning: searchc/1,2 and branch/1.
    Included by transfinal.pl (module transfinal).

    searchc(E) looks ahead, offline, for a conditional plan of E: a program
    of primitive actions, sim(A), ?(C) and if(P, Plan1, Plan2) that reaches
    a final configuration of E whatever P turns out to be at each
    branch(P) E passes. The step adds no action: the program continues
    as the plan, run online like any program, so each if(P, ...) is
    decided by what sensing has told by then.

    While planning, a step of E is one of
      - branch(P): the plan splits; the rest of E is planned twice, once
        from the history where P is assumed true (assume/4) and once where
        it is assumed false;
      - an action A: A is in the plan, and E goes on from the history
        with A;
      - ??(C) (history gains test(C)): ?(C) is in the plan;
      - a step without action: not in the plan;
      - commit: no backtracking to before it (when the rest has no plan,
        searchc has none).
    A sequence [E1|E2] is planned as E1's plan whose every leaf is then
    extended with a plan for E2, from the history of that leaf.
*/

construct(searchc(_)).
construct(searchc(_, _)).
construct(branch(_)).

trans_c(searchc(E), H, Plan, H) :-
    (   nb_current('$searchc', true)
    ->  Outer = true
    ;   Outer = false
    ),
    b_setval('$searchc', true),
    catch(cond_plan(E, H, Plan), searchc_commit_failed, fail),
    b_setval('$searchc', Outer).
final_c(searchc(E), H) :-
    final(E, H).

trans_c(searchc(E, _Msg), H, Plan, H) :-
    trans_c(searchc(E), H, Plan, H).
final_c(searchc(E, _), H) :-
    final(E, H).

% While planning, branch(P) marks the history (the planner takes the mark
% off); outside a plan it is a step with no effect.
trans_c(branch(P), H, [], H1) :-
    (   nb_current('$searchc', true)
    ->  H1 = [branch(P)|H]
    ;   H1 = H
    ).
final_c(branch(_), _) :-
    fail.

% cond_plan(+E, +H, -Plan): Plan is a conditional plan of E from H.
cond_plan(E, H, []) :-
    final(E, H).
cond_plan([E1|E2], H, Plan) :-
    E2 \== [],
    !,
    cond_plan(E1, H, Plan1),
    extend_plan(E2, H, Plan1, Plan).
cond_plan(branch(P), _, [if(P, [], [])]) :-
    !.
cond_plan(E, H, Plan) :-
    b_setval('$search_commit', false),
    trans(E, H, E1, H1),
    (   H1 = [branch(P)|H0],
        H0 == H
    ->  extend_plan(E1, H, [if(P, [], [])], Plan)
    ;   b_getval('$search_commit', true)
    ->  (   cond_plan(E1, H1, Plan)
        ->  true
        ;   throw(searchc_commit_failed)
        )
    ;   added(H, H1, Added),
        plan_step(Added, E1, H1, Plan)
    ).

plan_step([], E1, H1, Plan) :-
    cond_plan(E1, H1, Plan).
plan_step([test(C)], E1, H1, [?(C)|Plan]) :-
    !,
    H1 = [_|H],
    cond_plan(E1, H, Plan).
plan_step([A], E1, H1, [A|Plan]) :-
    cond_plan(E1, H1, Plan).

% extend_plan(+E, +H, +Plan0, -Plan): Plan is Plan0 with each of its
% leaves (reached at the history the leaf's branch assumes) extended by a
% plan for E.
extend_plan(E, H, [], Plan) :-
    !,
    cond_plan(E, H, Plan).
extend_plan(E, H, [if(P, P1, P2)], [if(P, Q1, Q2)]) :-
    !,
    assume(P, true, H, H1),
    extend_plan(E, H1, P1, Q1),
    assume(P, false, H, H2),
    extend_plan(E, H2, P2, Q2).
extend_plan(E, H, [?(C)|Rest], [?(C)|Rest1]) :-
    !,
    extend_plan(E, H, Rest, Rest1).
extend_plan(E, H, [A|Rest], [A|Rest1]) :-
    extend_plan(E, [A|H], Rest, Rest1).
