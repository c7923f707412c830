/*  Golog: sequence, tests, choice, conditionals, loops, pi, for.
    Included by transfinal.pl (module transfinal).
*/

construct([]).
construct([_|_]).
construct(?(_)).
construct(??(_)).
construct(ndet(_, _)).
construct(wndet(_, _)).
construct(rndet(_, _)).
construct(if(_, _, _)).
construct(if(_, _)).
construct(while(_, _)).
construct(star(_)).
construct(star(_, _)).
construct(pi(_, _)).
construct(pi(_, _, _)).
construct(rpi(_, _)).
construct(rpi(_, _, _)).
construct(for(_, _, _)).

final_c([], _).

% [E|L]: when E is final, L steps first (E skipped), then E steps.
trans_c([E|L], H, E1, H1) :-
    (   L == []
    ->  trans(E, H, E1, H1)
    ;   final(E, H),
        trans(L, H, E1, H1)
    ;   trans(E, H, E2, H1),
        seq_rest(E2, L, E1)
    ).
final_c([E|L], H) :-
    final(E, H),
    final(L, H).

seq_rest([], L, L) :- !.
seq_rest(E, L, [E|L]).

trans_c(?(C), H, [], H) :-
    test(C, H).

trans_c(??(C), H, [], [test(C)|H]) :-
    test(C, H).

trans_c(ndet(E1, E2), H, E, H1) :-
    (   trans(E1, H, E, H1)
    ;   trans(E2, H, E, H1)
    ).
final_c(ndet(E1, E2), H) :-
    (   final(E1, H)
    ->  true
    ;   final(E2, H)
    ).

% wndet: E2 is tried only when E1 has no step at all.
trans_c(wndet(E1, E2), H, E, H1) :-
    (   trans(E1, H, E, H1)
    *-> true
    ;   trans(E2, H, E, H1)
    ).
final_c(wndet(E1, E2), H) :-
    final(E1, H),
    final(E2, H).

trans_c(rndet(E1, E2), H, E, H1) :-
    random_order([E1, E2], Es),
    member(Ei, Es),
    trans(Ei, H, E, H1).
final_c(rndet(E1, E2), H) :-
    final_c(ndet(E1, E2), H).

% if: a ground condition is decided once; otherwise each of C and neg(C)
% may bind variables.
trans_c(if(C, E1), H, E, H1) :-
    trans_c(if(C, E1, []), H, E, H1).
trans_c(if(C, E1, E2), H, E, H1) :-
    (   ground(C)
    ->  (   holds(C, H)
        ->  trans(E1, H, E, H1)
        ;   trans(E2, H, E, H1)
        )
    ;   holds(C, H),
        trans(E1, H, E, H1)
    ;   holds(neg(C), H),
        trans(E2, H, E, H1)
    ).
final_c(if(C, E1), H) :-
    final_c(if(C, E1, []), H).
final_c(if(C, E1, E2), H) :-
    (   ground(C)
    ->  (   holds(C, H)
        ->  final(E1, H)
        ;   final(E2, H)
        )
    ;   holds(C, H),
        final(E1, H)
    ;   holds(neg(C), H),
        final(E2, H)
    ).

trans_c(while(C, E), H, Rest, H1) :-
    test(C, H),
    trans(E, H, E1, H1),
    seq_rest(E1, [while(C, E)], Rest).
final_c(while(C, E), H) :-
    (   \+ holds(C, H)
    ->  true
    ;   final(E, H)
    ).

% star: one last iteration before iterating again.
trans_c(star(E), H, Rest, H1) :-
    trans(E, H, E1, H1),
    (   Rest = E1
    ;   seq_rest(E1, [star(E)], Rest)
    ).
final_c(star(_), _).

trans_c(star(E, N), H, Rest, H1) :-
    must_be(integer, N),
    N > 0,
    trans(E, H, E1, H1),
    (   Rest = E1
    ;   N1 is N - 1,
        seq_rest(E1, [star(E, N1)], Rest)
    ).
final_c(star(_, _), _).

trans_c(pi(V, E), H, E1, H1) :-
    bind(V, E, E2),
    trans(E2, H, E1, H1).
final_c(pi(V, E), H) :-
    bind(V, E, E1),
    final(E1, H).

trans_c(pi(V, D, E), H, E1, H1) :-
    bind_in(V, D, E, E2),
    trans(E2, H, E1, H1).
final_c(pi(V, D, E), H) :-
    bind_in(V, D, E, E1),
    final(E1, H).

trans_c(rpi(V, D, E), H, E1, H1) :-
    bind_in(r(V), D, E, E2),
    trans(E2, H, E1, H1).
final_c(rpi(V, D, E), H) :-
    bind_in(r(V), D, E, E1),
    final(E1, H).

trans_c(rpi(Vs, E), H, E1, H1) :-
    rbind(Vs, E, E2),
    trans(E2, H, E1, H1).
final_c(rpi(Vs, E), H) :-
    rbind(Vs, E, E1),
    final(E1, H).

trans_c(for(V, D, E), H, E1, H1) :-
    for_sequence(V, D, E, Seq),
    trans(Seq, H, E1, H1).
final_c(for(V, D, E), H) :-
    for_sequence(V, D, E, Seq),
    final(Seq, H).

% Ground conditions have at most one useful solution: no choice point.
test(C, H) :-
    (   ground(C)
    ->  holds(C, H),
        !
    ;   holds(C, H)
    ).

% bind(+Spec, +E, -E1): E1 is E with the names of Spec made variables;
% Spec is a name, a Prolog variable, (Name,Domain), or a list of these.
bind(V, E, E) :-
    var(V),
    !.
bind([], E, E) :-
    !.
bind([V|Vs], E, E1) :-
    !,
    bind(V, E, E2),
    bind(Vs, E2, E1).
bind((V, D), E, E1) :-
    !,
    bind_in(V, D, E, E1).
bind(V, E, E1) :-
    subv(V, _, E, E1).

% bind_in(+Spec, +D, +E, -E1): a value of domain D for V, in D's order
% (random order for r(V)).
bind_in(r(V), D, E, E1) :-
    !,
    getdomain(D, L),
    reseed_random,
    random_permutation(L, L1),
    subv(V, X, E, E1),
    member(X, L1).
bind_in(V, D, E, E1) :-
    subv(V, X, E, E1),
    domain(X, D).

rbind(V, E, E1) :-
    \+ is_list(V),
    !,
    rbind([V], E, E1).
rbind([], E, E).
rbind([(V, D)|Vs], E, E1) :-
    !,
    bind_in(r(V), D, E, E2),
    rbind(Vs, E2, E1).
rbind([V|Vs], E, E1) :-
    bind(V, E, E2),
    rbind(Vs, E2, E1).

for_sequence(V, D, E, Seq) :-
    getdomain(D, L),
    instances(L, V, E, Seq).

instances([], _, _, []).
instances([X|Xs], V, E, [Ex|Exs]) :-
    subv(V, X, E, Ex),
    instances(Xs, V, E, Exs).

random_order(L, L1) :-
    reseed_random,
    random_permutation(L, L1).
