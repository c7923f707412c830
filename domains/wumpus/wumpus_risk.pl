:- module(wumpus_risk,
          [ frontier_risks/3,
            pit_probabilities/6,
            risk_choice/4,
            risk_choices/4,
            risk_value/1
          ]).
/** <module> How dangerous the squares next to the explored region are

The risk-aware Wumpus controller (domains/wumpus/wumpus.pl, controller 2)
asks this library, when no square is known safe any more, how likely each
frontier square (unvisited, next to a visited one) is to hold a pit or the
Wumpus, and which one to step onto, if any.

Pits: every square but the entrance holds a pit with the prior probability
P (the generator's ppits/100), independently. The percepts constrain them:
a breezy visited square has at least one pit among its neighbours (the
squares next to a visited square without a breeze are known pit-free
already, the projector says so). The pit probabilities of the squares
these constraints mention are computed exactly, by enumerating the pit
configurations consistent with the constraints, weighted by the prior;
the squares fall into independent groups (those linked by a common breezy
neighbour), each enumerated on its own with pruning, so the cost is that
of the largest group, not of the whole frontier.

Wumpus: one, uniformly on the squares without a pit (not the entrance),
as the device's generator (devices/wumpus/wumpus_world.cpp) draws it
after the pits. The projector's possible values of locWumpus (what the
stenches and the arrow left) are the candidates; pits and Wumpus are
counted jointly (frontier_risks/3): a candidate is weighed by its chance
to be pit-free, and a candidate's pit chance is lowered by its being
one of the few places left for the Wumpus.

Squares are loc(X, Y) on an N×N grid, as in wumpus.pl.
*/

:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
:- use_module(library(apply)).

%!  risk_value(-V) is det.
%
%   The points the agent expects to gain by surviving one risky step
%   (going on exploring with a chance at the gold), against 1000 for dying.
%   A risky step pays when (1 - Pd) * V > Pd * 1000, i.e. Pd below
%   V / (V + 1000): 0.31 for V = 450. The value is set a priori, as about
%   half the gold's 1000 (the gold is beyond the frontier, and one risky
%   step is often followed by another), not fitted to any set of worlds.
risk_value(450).

%!  pit_probabilities(+N, +PPit, +Breezy, +KnownFree, +KnownPits, -Probs) is det.
%
%   Probs is a list Square-P for every square mentioned by a breeze
%   constraint whose pit status is unknown: Breezy are the visited squares
%   that felt a breeze, KnownFree the squares known to be pit-free
%   (visited ones included), KnownPits those known to hold one (a breeze
%   next to one of them says nothing more), N the grid size, PPit the prior.
pit_probabilities(N, PPit, Breezy, KnownFree, KnownPits, Probs) :-
    sort(KnownFree, Free),
    sort(KnownPits, Pits),
    pit_groups(N, Breezy, Free, Pits, Groups),
    foldl(group_probabilities(PPit), Groups, [], Probs0),
    keysort(Probs0, Probs).

breeze_constraint(N, Free, B, Cs0, Cs) :-
    findall(L, ( neighbour(N, B, L), \+ ord_memberchk(L, Free) ), Ls0),
    sort(Ls0, Ls),
    (   Ls == []
    ->  Cs = Cs0        % inconsistent with the knowledge; ignore
    ;   Cs = [Ls|Cs0]
    ).

neighbour(N, loc(X, Y), loc(X1, Y1)) :-
    member(DX-DY, [1-0, -1-0, 0-1, 0-(-1)]),
    X1 is X + DX, Y1 is Y + DY,
    X1 >= 1, X1 =< N, Y1 >= 1, Y1 =< N.

% components(+Constraints, -Groups): Groups, each g(Squares, Constraints),
% the constraints linked by common squares.
components([], []).
components([C|Cs], [g(Sq, Group)|Groups]) :-
    grow(C, Cs, [C], Group, Rest),
    append(Group, Sq0), sort(Sq0, Sq),
    components(Rest, Groups).

grow(Squares, Cs, Acc, Group, Rest) :-
    partition([C]>>(ord_intersect(C, Squares)), Cs, In, Out),
    (   In == []
    ->  Group = Acc, Rest = Cs
    ;   foldl([C, S0, S]>>ord_union(S0, C, S), In, Squares, Squares1),
        append(Acc, In, Acc1),
        grow(Squares1, Out, Acc1, Group, Rest)
    ).

% Exact marginals of one group: enumerate the squares in order; a
% constraint is checked as soon as its last square is assigned.
group_probabilities(PPit, Group, Probs0, Probs) :-
    group_configs(PPit, Group, Indexed, Configs),
    foldl([W-_, Z0, Z]>>(Z is Z0 + W), Configs, 0.0, Z),
    foldl(square_probability(Configs, Z), Indexed, Probs0, Probs).

% group_configs(+PPit, +Group, -Indexed, -Configs): Indexed the group's
% squares numbered Square-I; Configs every consistent pit configuration
% W-Pits, Pits the indices of its pits, W its prior weight.
group_configs(PPit, g(Squares, Cs), Indexed, Configs) :-
    length(Squares, K),
    numlist(1, K, Is),
    pairs_keys_values(Indexed, Squares, Is),
    maplist(constraint_indices(Indexed), Cs, ICs),
    findall(W-Pits, enumerate(Is, ICs, PPit, [], 1.0, W, Pits), Configs).

constraint_indices(Indexed, C, Last-Is) :-
    maplist([S, I]>>memberchk(S-I, Indexed), C, Is0),
    sort(Is0, Is),
    last(Is, Last).

enumerate([], _, _, Pits, W, W, Pits).
enumerate([I|Is], Cs, P, Pits0, W0, W, Pits) :-
    (   Pits1 = [I|Pits0], W1 is W0 * P
    ;   Pits1 = Pits0, W1 is W0 * (1 - P)
    ),
    forall(member(I-CIs, Cs), ( member(J, CIs), memberchk(J, Pits1) -> true )),
    enumerate(Is, Cs, P, Pits1, W1, W, Pits).

square_probability(Configs, Z, S-I, Probs0, [S-P|Probs0]) :-
    foldl([W-Pits, A0, A]>>( memberchk(I, Pits) -> A is A0 + W ; A = A0 ), Configs, 0.0, ZI),
    (   Z > 0 -> P is ZI / Z ; P = 0.0 ).

%!  frontier_risks(+Knowledge, -Risks, -Options) is det.
%
%   Knowledge is k(N, PPit, Visited, Breezy, KnownFree, KnownPits,
%   WumpusCandidates, WumpusAlive) (WumpusAlive true or false); Risks a
%   list risk(Square, PPit, PWumpus) for every unvisited square next to a
%   visited one that is not known to hold a pit, least risky first (by
%   pit, then Wumpus probability). Options is unused, [] (kept for the
%   caller's future use).
%
%   The probabilities are those of the pits and the Wumpus jointly, as
%   the device's generator draws them: pits independently with the prior
%   PPit, then the Wumpus uniformly among the squares without a pit (not
%   the entrance). Given the percepts, a world is a pit configuration S
%   consistent with the breezes and a Wumpus square w among the
%   candidates C (what the stenches and the arrow left, known pits
%   removed), w not in S; its weight is prior(S). So
%
%     P(Wumpus at c) = P0(c free) / M, M = sum over C of P0(c free)
%     P(pit at x)    = E0[pit(x) * T(S)] / M, T(S) = |C \ S|
%
%   where P0 and E0 are the pit-only posterior (pit_probabilities/6) and
%   M = E0[T]. A candidate in a pit is one candidate less, so a square
%   that may hold the Wumpus is a little less likely to hold a pit than
%   the breezes alone say. T(S) is a sum over the independent groups, so
%   E0[pit(x) T] needs, besides each group's own enumeration, only every
%   other group's E0 of its share of T. (The generator's 1/|free squares|
%   for the Wumpus varies with the number of pits by under 2% a pit; it
%   is left out.)
frontier_risks(k(N, PPit, Visited, Breezy, KnownFree, KnownPits, WCands, Alive), Risks, []) :-
    sort(Visited, V),
    sort(KnownPits, KP),
    sort(KnownFree, Free),
    (   Alive == true
    ->  sort(WCands, WC0),
        ord_subtract(WC0, KP, WC)
    ;   WC = []
    ),
    pit_groups(N, Breezy, Free, KP, Groups),
    maplist(group_stats(PPit, WC), Groups, Stats),
    wumpus_mass(Stats, WC, Free, PPit, M),
    findall(L, ( member(S, V), neighbour(N, S, L), \+ ord_memberchk(L, V), \+ ord_memberchk(L, KP) ), F0),
    sort(F0, Frontier),
    findall(r(PP, PW, L),
            ( member(L, Frontier),
              joint_risk(L, PPit, Free, WC, Stats, M, PP, PW)
            ),
            Rs0),
    msort(Rs0, Rs),
    findall(risk(L, PP, PW), member(r(PP, PW, L), Rs), Risks).

% pit_groups(+N, +Breezy, +Free, +KnownPits, -Groups): the breeze
% constraints not explained by a known pit, in independent groups
% g(Squares, Constraints).
pit_groups(N, Breezy, Free, Pits, Groups) :-
    exclude([B]>>( neighbour(N, B, L), ord_memberchk(L, Pits) ), Breezy, Open),
    foldl(breeze_constraint(N, Free), Open, [], Cs0),
    sort(Cs0, Cs),
    components(Cs, Groups).

% group_stats(+PPit, +Cands, +Group, -Stats): Stats is
% st(Squares, En, Marginals), En the pit-only expectation of the number
% of the group's Wumpus candidates without a pit, Marginals a list
% Square-p(P0, A), P0 the pit-only marginal, A = E0[pit * n].
group_stats(PPit, Cands, g(Squares, Cs), st(Squares, En, Ms)) :-
    group_configs(PPit, g(Squares, Cs), Indexed, Configs),
    include([S-_]>>ord_memberchk(S, Cands), Indexed, CIs0),
    pairs_values(CIs0, CIs),
    length(CIs, NC),
    findall(W-Pits-Nf,
            ( member(W-Pits, Configs),
              aggregate_all(count, ( member(I, CIs), memberchk(I, Pits) ), NP),
              Nf is NC - NP ),
            WCs),
    foldl([W-_-_, Z0, Z]>>(Z is Z0 + W), WCs, 0.0, Z),
    foldl([W-_-Nf, E0, E]>>(E is E0 + W * Nf), WCs, 0.0, EZ),
    (   Z > 0 -> En is EZ / Z ; En = 0.0 ),
    findall(S-p(P0, A),
            ( member(S-I, Indexed),
              foldl([W-Pits-Nf, a(X0, Y0), a(X, Y)]>>
                        (   memberchk(I, Pits)
                        ->  X is X0 + W, Y is Y0 + W * Nf
                        ;   X = X0, Y = Y0
                        ),
                    WCs, a(0.0, 0.0), a(ZI, AI)),
              (   Z > 0 -> P0 is ZI / Z, A is AI / Z ; P0 = 0.0, A = 0.0 )
            ),
            Ms).

% wumpus_mass(+Stats, +Cands, +Free, +PPit, -M): the pit-only expected
% number of candidates without a pit.
wumpus_mass(Stats, Cands, Free, PPit, M) :-
    foldl([st(_, En, _), M0, M1]>>(M1 is M0 + En), Stats, 0.0, MG),
    foldl([C, M0, M1]>>
              (   ord_memberchk(C, Free) -> M1 is M0 + 1
              ;   in_group(C, Stats, _) -> M1 = M0
              ;   M1 is M0 + 1 - PPit
              ),
          Cands, MG, M).

in_group(L, Stats, st(Sq, En, Ms)) :-
    member(st(Sq, En, Ms), Stats),
    ord_memberchk(L, Sq),
    !.

% joint_risk(+L, +PPit, +Free, +Cands, +Stats, +M, -PPitL, -PWumpusL)
joint_risk(L, PPit, Free, Cands, Stats, M, PP, PW) :-
    (   ord_memberchk(L, Free)
    ->  P0 = 0.0, A = 0.0, En = 0.0
    ;   in_group(L, Stats, st(_, En, Ms))
    ->  memberchk(L-p(P0, A), Ms)
    ;   P0 = PPit,                      % unconstrained: the prior
        (   ord_memberchk(L, Cands) -> En = 1 - PPit ; En = 0.0 ),
        A = 0.0                         % a pit here: not a candidate
    ),
    (   M > 0
    ->  PP is (A + P0 * (M - En)) / M,
        (   ord_memberchk(L, Cands) -> PW is (1 - P0) / M ; PW = 0.0 )
    ;   PP = P0, PW = 0.0               % dead (or no candidate left)
    ).

%!  risk_choice(+Knowledge, +HasArrow, -Choice, -Pd) is semidet.
%
%   The frontier square worth stepping onto, if any: Choice is
%   step(Square, Shoot), Shoot `true` when the arrow should first be shot
%   through Square (the Wumpus may be there, the arrow is still there and
%   its 10 points are worth less than the risk it removes), Pd the
%   probability of dying by the step (after the shot, if any). Fails when
%   no step pays (risk_value/1) or there is no frontier.
risk_choice(K, HasArrow, Choice, Pd) :-
    risk_choices(K, HasArrow, [Choice|_], Pd).

%!  risk_choices(+Knowledge, +HasArrow, -Choices, -Pd) is semidet.
%
%   Like risk_choice/4, Choices all the steps as little risky as the best
%   one (Pd within 1e-9), for the caller to break the tie (the nearest).
risk_choices(K, HasArrow, Choices, Pd) :-
    frontier_risks(K, Risks, _),
    risk_value(V),
    findall(Pd0-c(L0, Shoot0),
            ( member(risk(L0, PP, PW), Risks),
              (   HasArrow == true, PW * (1000 + V) > 10
              ->  Shoot0 = true, Pd0 is PP
              ;   Shoot0 = false, Pd0 is min(1.0, PP + PW)
              )
            ),
            Cands0),
    keysort(Cands0, [Pd-C0|Cands]),
    (1 - Pd) * V > Pd * 1000,
    findall(step(L, Shoot), ( member(P1-c(L, Shoot), [Pd-C0|Cands]), P1 - Pd < 1.0e-9 ), Choices).
