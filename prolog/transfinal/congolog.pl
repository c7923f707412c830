/*  ConGolog: concurrency, interrupts, gexec, goal, atomic, sync.
    Included by transfinal.pl (module transfinal).
*/

construct(conc(_, _)).
construct(pconc(_, _)).
construct(iconc(_)).
construct(rconc(_, _)).
construct(rconc(_)).
construct(rrobin(_)).
construct(interrupt(_, _)).
construct(interrupt(_, _, _)).
construct(prioritized_interrupts(_)).
construct(prioritized_interrupts_simple(_)).
construct(executed_interrupts(_, _, _)).
construct(gexec(_, _)).
construct(gexec_first(_, _, _, _)).
construct(goal(_, _, _, _)).
construct(atomic(_)).
construct(sync(_)).

% conc: E1's steps first, then E2's.
trans_c(conc(E1, E2), H, E, H1) :-
    (   trans(E1, H, E3, H1),
        pair(conc, E3, E2, E)
    ;   trans(E2, H, E3, H1),
        pair(conc, E1, E3, E)
    ).
final_c(conc(E1, E2), H) :-
    final(E1, H),
    final(E2, H).

% pconc: E2 moves only when E1 has no step.
% An interrupt with a ground condition is decided here with one test of
% the condition (the five system interrupts of every
% prioritized_interrupts/1 step, which nearly always find it false): false,
% it cannot move and is passed over at once; true, it makes its step
% (ground_interrupt_step/5) without the condition being tested again.
trans_c(pconc(E1, E2), H, E, H1) :-
    E1 = interrupt(C, Body),
    ground(C),
    !,
    (   once(holds(C, H)),
        ground_interrupt_step(C, Body, H, E3, H1)
    *-> pair(pconc, E3, E2, E)
    ;   trans(E2, H, E3, H1),
        pair(pconc, E1, E3, E)
    ).
trans_c(pconc(E1, E2), H, E, H1) :-
    (   trans(E1, H, E3, H1)
    *-> pair(pconc, E3, E2, E)
    ;   trans(E2, H, E3, H1),
        pair(pconc, E1, E3, E)
    ).
final_c(pconc(E1, E2), H) :-
    final(E1, H),
    final(E2, H).

% A finished branch leaves the other one alone.
pair(_, [], E, E) :- !.
pair(_, E, [], E) :- !.
pair(Op, E1, E2, E) :-
    E =.. [Op, E1, E2].

trans_c(iconc(E), H, conc(E1, iconc(E)), H1) :-
    trans(E, H, E1, H1).
final_c(iconc(_), _).

trans_c(rconc(E1, E2), H, E, H1) :-
    (   reseed_random,
        random(2) =:= 0
    ->  trans_c(conc(E1, E2), H, E, H1)
    ;   trans_c(conc(E2, E1), H, E, H1)
    ).
final_c(rconc(E1, E2), H) :-
    final(E1, H),
    final(E2, H).

trans_c(rconc(L), H, rconc(L1), H1) :-
    must_be(list, L),
    reseed_random,
    random_permutation(L, Perm),
    member(Ei, Perm),
    trans(Ei, H, Ei1, H1),
    replace_one(L, Ei, Ei1, L1).
final_c(rconc(L), H) :-
    final_all(L, H).

% rrobin: the first program (in turn order) that steps goes last.
trans_c(rrobin(L), H, rrobin(L1), H1) :-
    must_be(list, L),
    append(Before, [Ei|After], L),
    trans(Ei, H, Ei1, H1),
    append([After, Before, [Ei1]], L1).
final_c(rrobin(L), H) :-
    final_all(L, H).

final_all(L, H) :-
    forall(member(E, L), final(E, H)).

replace_one([X|Xs], Y, Z, [Z|Xs]) :-
    X == Y,
    !.
replace_one([X|Xs], Y, Z, [X|Ys]) :-
    replace_one(Xs, Y, Z, Ys).

% A ground condition (the system interrupts' haveExecuted(halt), ...) is
% tested first: most steps of prioritized_interrupts/1 find it false, and
% then the while and the if need not be entered at all. When it holds, the
% step is the one the while would make (condition, body, the while again).
trans_c(interrupt(C, E), H, Rest, H1) :-
    ground(C),
    !,
    holds(C, H),
    !,
    ground_interrupt_step(C, E, H, Rest, H1).

% The step of interrupt(C, E) once its ground condition C holds.
ground_interrupt_step(C, E, H, Rest, H1) :-
    test(interrupts_running, H),
    trans(E, H, E1, H1),
    seq_rest(E1, [while(interrupts_running, if(C, E, ?(false)))], Rest).
trans_c(interrupt(C, E), H, E1, H1) :-
    trans(while(interrupts_running, if(C, E, ?(false))), H, E1, H1).
final_c(interrupt(C, E), H) :-
    final(while(interrupts_running, if(C, E, ?(false))), H).

trans_c(interrupt(V, C, E), H, E1, H1) :-
    trans(while(interrupts_running, pi(V, if(C, E, ?(false)))), H, E1, H1).
final_c(interrupt(V, C, E), H) :-
    final(while(interrupts_running, pi(V, if(C, E, ?(false)))), H).

% The system interrupts come first, the program's next, highest priority
% first; stop_interrupts when none of them can move.
trans_c(prioritized_interrupts(L), H, E1, H1) :-
    interrupts_program(L, E),
    trans(E, H, E1, H1).
final_c(prioritized_interrupts(L), H) :-
    interrupts_program(L, E),
    final(E, H).

% prioritized_interrupts_simple(L): the program's interrupts only, no
% system ones.
trans_c(prioritized_interrupts_simple(L), H, E1, H1) :-
    must_be(list, L),
    foldr_pconc(L, E),
    trans(E, H, E1, H1).
final_c(prioritized_interrupts_simple(L), H) :-
    must_be(list, L),
    foldr_pconc(L, E),
    final(E, H).

interrupts_program(L, E) :-
    must_be(list, L),
    interrupts_hook(L, E0),
    !,
    E = E0.
interrupts_program(L, E) :-
    system_interrupts(S),
    findall(I, system_interrupt(I), Extra),
    append([S, Extra, L], All),
    grouped_pconc(All, E).

% The interrupts that lead All and fire when an action has been executed
% (the system interrupts: haveExecuted(halt), haveExecuted(abort), ...)
% become one executed_interrupts/3 group before the pconc chain of the
% rest: at nearly every step none of them can fire, and the group finds
% that with one test of their conditions' disjunction instead of one
% pconc level and one test each.
grouped_pconc(All, E) :-
    executed_prefix(All, Group, Rest),
    foldr_pconc(Rest, E0),
    (   Group = [_, _|_]
    ->  group_condition(Group, Any),
        E = executed_interrupts(Group, Any, E0)
    ;   interrupt_chain(Group, E0, E)
    ).

executed_prefix([I|Is], [I|Group], Rest) :-
    I = interrupt(haveExecuted(A), _),
    ground(A),
    !,
    executed_prefix(Is, Group, Rest).
executed_prefix(Rest, [], Rest).

group_condition([interrupt(C, _)], C) :- !.
group_condition([interrupt(C, _)|Is], or(C, Any)) :-
    group_condition(Is, Any).

%   interrupt_chain(+Interrupts, +E2, -E): the pconc chain the group
%   stands for, Interrupts (highest priority first) before E2; a finished
%   E2 ([]) leaves the last interrupt alone, as pair/4 does.
interrupt_chain([], E2, E2).
interrupt_chain([I|Is], E2, E) :-
    interrupt_chain(Is, E2, E3),
    pair(pconc, I, E3, E).

% executed_interrupts(Is, Any, E2) is the pconc chain of the interrupts Is
% before E2, Any the disjunction of their (ground) conditions. When Any is
% false, none of Is can move and E2 steps; when it holds, the chain itself
% steps, exactly as it would have, and is a group again once the interrupt
% that fired has done its body (a system interrupt's body is one action):
% otherwise one halt, pause or debug would leave the rest of the run on
% the chain.
trans_c(executed_interrupts(Is, Any, E2), H, E, H1) :-
    (   \+ holds(Any, H)
    ->  trans(E2, H, E3, H1),
        (   E3 == []
        ->  interrupt_chain(Is, [], E)
        ;   E = executed_interrupts(Is, Any, E3)
        )
    ;   interrupt_chain(Is, E2, Chain),
        trans(Chain, H, E4, H1),
        (   regrouped(Is, E4, E3)
        ->  E = executed_interrupts(Is, Any, E3)
        ;   E = E4
        )
    ).

%   regrouped(+Is, +Chain, -E2): Chain is the chain of Is before E2, each
%   interrupt of Is at rest: as written, or as the loop it is after its
%   body is done ([while(interrupts_running, if(C, E, ?(false)))], which
%   steps as interrupt(C, E) does).
regrouped([], E2, E2) :-
    E2 \== [].
regrouped([interrupt(C, X)|Is], pconc(Level, Chain), E2) :-
    at_rest(Level, C, X),
    regrouped(Is, Chain, E2).

at_rest(interrupt(C0, X0), C, X) :-
    C0 == C,
    X0 == X.
at_rest([while(interrupts_running, if(C0, X0, ?(false)))], C, X) :-
    C0 == C,
    X0 == X.
final_c(executed_interrupts(Is, _, E2), H) :-
    interrupt_chain(Is, E2, Chain),
    final(Chain, H).

%!  interrupts_hook(+L, -E) is semidet.
%
%   Multifile: E is the whole program prioritized_interrupts(L) stands
%   for, when an interpreter of its own defines it (the vanilla
%   interpreters: `[start_interrupts, ...]`, given by prolog/legacy/).
:- multifile interrupts_hook/2.

%!  system_interrupt(-Interrupt) is nondet.
%
%   Multifile: more system interrupts, after the standard ones (the
%   2024-25 system exogenous actions, given by prolog/legacy/).
:- multifile system_interrupt/1.

foldr_pconc([], stop_interrupts).
foldr_pconc([I|Is], pconc(I, E)) :-
    foldr_pconc(Is, E).

system_interrupts([ interrupt(haveExecuted(halt), halt_exec),
                    interrupt(haveExecuted(abort), abort_exec),
                    interrupt(haveExecuted(pause), break_exec),
                    interrupt(haveExecuted(reset), reset_exec),
                    interrupt(haveExecuted(debug), debug_exec)
                  ]).

% gexec(C,E), guarded execution. By default (and in the 2002-2015
% system) C, a fluent, is assumed true for E's first step: the step records
% e(C, true) in the history (one entry per step: E's own first step,
% computed under the assumption, follows as the next step), and
% afterwards E runs while C holds; abort(C) makes C false and so stops
% it (E then runs as gexec2(C, E), extensions.pl). An application of the 2024-25 system (legacy_semantics/2 says
% gen2024) gets that system's meaning: every step of E, the first too,
% needs C to hold, and gexec(C,E) may end once C is false.
trans_c(gexec(C, E), H, E1, H1) :-
    (   gexec_semantics(gen2024)
    ->  holds(C, H),
        trans(E, H, E2, H1),
        E1 = gexec(C, E2)
    ;   assumable(C)
    ->  assume(C, true, H, H2),
        trans(E, H2, E2, H3),
        E1 = gexec_first(C, E, E2, H3),
        H1 = H2
    ;   trans(E, H, E2, H1),
        E1 = gexec2(C, E2)
    ).
final_c(gexec(C, E), H) :-
    (   gexec_semantics(gen2024)
    ->  (   \+ holds(C, H)
        ->  true
        ;   final(E, H)
        )
    ;   final(E, H)
    ).

% Only a fluent can be assumed (recorded as e(F, true)); a condition
% that is no fluent is not checked for the first step.
assumable(C) :-
    callable(C),
    member(Decl, [rel_fluent, fun_fluent, prim_fluent]),
    current_predicate(user:Decl/1),
    Goal =.. [Decl, C],
    \+ \+ call(user:Goal),
    !.

% gexec_first(C, E, E1, H1): E's first step to (E1, H1) was found under
% the assumption just recorded; it is taken when the history is still
% the one it was found at, else E steps again from the history at hand.
trans_c(gexec_first(C, _, E1, H1), H, gexec2(C, E1), H1) :-
    first_step_current(H1, H),
    !.
trans_c(gexec_first(C, E, _, _), H, gexec2(C, E1), H1) :-
    trans(E, H, E1, H1).
final_c(gexec_first(_, E, _, _), H) :-
    final(E, H).

first_step_current(H1, H) :-
    (   H1 == H
    ->  true
    ;   H1 = [_|T],
        T == H
    ).

% legacy_semantics(Construct, Generation): filled by prolog/legacy for an
% application of a legacy system whose Construct meant something else.
:- multifile legacy_semantics/2.
:- dynamic legacy_semantics/2.

gexec_semantics(G) :-
    legacy_semantics(gexec, G0),
    !,
    G = G0.

% goal(S,E,F,R): E until S holds; once F holds (and S does not), R.
trans_c(goal(S, E, F, R), H, E1, H1) :-
    \+ holds(S, H),
    (   holds(F, H)
    ->  trans(R, H, E1, H1)
    ;   trans(E, H, E2, H1),
        E1 = goal(S, E2, F, R)
    ).
final_c(goal(S, _, F, R), H) :-
    (   holds(S, H)
    ->  true
    ;   holds(F, H),
        final(R, H)
    ).

% atomic(E): E's steps up to and including its next action, as one step.
trans_c(atomic(E), H, atomic(E1), H1) :-
    atomic_steps(E, H, E1, H1).
final_c(atomic(E), H) :-
    final(E, H).

atomic_steps(E, H, E1, H1) :-
    trans(E, H, E2, H2),
    (   H2 == H
    ->  (   atomic_steps(E2, H, E1, H1)
        ;   final(E2, H),
            E1 = E2,
            H1 = H
        )
    ;   E1 = E2,
        H1 = H2
    ).

% sync(L): every program of L steps with the same action.
trans_c(sync([E|Es]), H, sync([E1|Es1]), H1) :-
    trans(E, H, E1, H1),
    H1 \== H,
    sync_rest(Es, H, H1, Es1).
sync_rest([], _, _, []).
sync_rest([E|Es], H, H1, [E1|Es1]) :-
    trans(E, H, E1, H1),
    sync_rest(Es, H, H1, Es1).

final_c(sync(L), H) :-
    final_all(L, H).
