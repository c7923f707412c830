/*  The Wumpus risk library (domains/wumpus/wumpus_risk.pl): exact pit
    marginals from breeze constraints, compared with brute-force counts
    over every pit configuration of the squares involved; Wumpus
    probabilities; the choice of a risky step and of a shot.
*/
:- use_module(library(plunit)).
:- use_module('../../../domains/wumpus/wumpus_risk').

close_to(X, Y) :- abs(X - Y) < 1.0e-9.

% brute(+Squares, +Constraints, +P, +S, -Prob): P(pit at S | every
% constraint has a pit), over all 2^|Squares| configurations.
brute(Squares, Cs, P, S, Prob) :-
    findall(W-Pits,
            ( subset_of(Squares, Pits),
              forall(member(C, Cs), ( member(X, C), memberchk(X, Pits) -> true )),
              length(Squares, N), length(Pits, K),
              W is P ** K * (1 - P) ** (N - K) ),
            Configs),
    aggregate_all(sum(W), member(W-_, Configs), Z),
    aggregate_all(sum(W), ( member(W-Pits, Configs), memberchk(S, Pits) ), ZS),
    Prob is ZS / Z.

% brute_joint(+Squares, +Constraints, +Cands, +P, +S, -PPit, -PWumpus):
% pits and Wumpus jointly, as the generator draws them (pits with prior P,
% then the Wumpus uniformly on a pit-free candidate): every pit
% configuration of Squares satisfying the constraints, every Wumpus square
% of Cands without a pit. (The 1/|free squares| factor is left out, as
% in the library.)
brute_joint(Squares, Cs, Cands, P, S, PPit, PW) :-
    length(Squares, N),
    findall(W-Pits-Wu,
            ( subset_of(Squares, Pits),
              forall(member(C, Cs), ( member(X, C), memberchk(X, Pits) -> true )),
              length(Pits, K),
              W is P ** K * (1 - P) ** (N - K),
              member(Wu, Cands), \+ memberchk(Wu, Pits) ),
            Worlds),
    aggregate_all(sum(W), member(W-_-_, Worlds), Z),
    aggregate_all(sum(W), ( member(W-Pits-_, Worlds), memberchk(S, Pits) ), ZP),
    aggregate_all(sum(W), member(W-_-S, Worlds), ZW),
    PPit is ZP / Z,
    PW is ZW / Z.

joint_matches_brute(K, Squares, Cs, Cands, P) :-
    frontier_risks(K, Rs, _),
    Rs \== [],
    forall(member(risk(L, PP, PW), Rs),
           (   memberchk(L, Squares)
           ->  brute_joint(Squares, Cs, Cands, P, L, BP, BW),
               close_to(PP, BP), close_to(PW, BW)
           ;   PP =:= 0
           )).

subset_of([], []).
subset_of([X|Xs], [X|Ys]) :- subset_of(Xs, Ys).
subset_of([_|Xs], Ys) :- subset_of(Xs, Ys).

:- begin_tests(wumpus_risk).

test(breeze_at_entrance_two_candidates) :-
    % one pit at least among (2,1), (1,2): 0.1 / (1 - 0.81) each
    pit_probabilities(8, 0.1, [loc(1, 1)], [loc(1, 1)], [], Ps),
    Ps = [loc(1, 2)-A, loc(2, 1)-B],
    close_to(A, 0.1 / 0.19), close_to(B, A).

test(shared_square_matches_brute_force) :-
    % breezes at (2,1) and (1,2): (2,2) explains both
    pit_probabilities(8, 0.1, [loc(2, 1), loc(1, 2)], [loc(1, 1), loc(2, 1), loc(1, 2)], [], Ps),
    Sq = [loc(1, 3), loc(2, 2), loc(3, 1)],
    Cs = [[loc(3, 1), loc(2, 2)], [loc(1, 3), loc(2, 2)]],
    forall(member(S, Sq),
           ( memberchk(S-P, Ps), brute(Sq, Cs, 0.1, S, Q), close_to(P, Q) )).

test(chain_of_breezes_matches_brute_force) :-
    % a row of visited breezy squares (1,1)..(4,1), nothing above known
    Free = [loc(1, 1), loc(2, 1), loc(3, 1), loc(4, 1)],
    pit_probabilities(8, 0.2, Free, Free, [], Ps),
    Sq = [loc(1, 2), loc(2, 2), loc(3, 2), loc(4, 2), loc(5, 1)],
    Cs = [[loc(1, 2)], [loc(2, 2)], [loc(3, 2)], [loc(4, 2), loc(5, 1)]],
    length(Ps, 5),
    forall(member(S, Sq),
           ( memberchk(S-P, Ps), brute(Sq, Cs, 0.2, S, Q), close_to(P, Q) )).

test(known_pit_explains_the_breeze) :-
    pit_probabilities(8, 0.1, [loc(2, 1), loc(1, 2)], [loc(1, 1), loc(2, 1), loc(1, 2)], [loc(3, 1)], Ps),
    Ps = [loc(1, 3)-A, loc(2, 2)-B],
    close_to(A, 0.1 / 0.19), close_to(B, A).

test(independent_groups) :-
    % two breezes far apart: each group on its own
    Free = [loc(1, 1), loc(2, 1), loc(3, 1), loc(4, 1), loc(5, 1), loc(6, 1), loc(1, 2),
            loc(2, 2), loc(3, 2), loc(4, 2), loc(5, 2), loc(6, 2)],
    pit_probabilities(8, 0.1, [loc(1, 2), loc(6, 1)], Free, [], Ps),
    memberchk(loc(1, 3)-A, Ps), close_to(A, 1.0),
    memberchk(loc(7, 1)-B, Ps), close_to(B, 1.0).

test(wumpus_weighed_by_pit_free) :-
    % stench at (1,1): the Wumpus at (2,1) or (1,2); no breeze: no pits
    frontier_risks(k(8, 0.1, [loc(1, 1)], [], [loc(1, 1), loc(2, 1), loc(1, 2)], [],
                     [loc(2, 1), loc(1, 2)], true), Rs, _),
    Rs = [risk(loc(1, 2), 0.0, A), risk(loc(2, 1), 0.0, B)],
    close_to(A, 0.5), close_to(B, 0.5).

test(dead_wumpus_no_risk) :-
    frontier_risks(k(8, 0.1, [loc(1, 1)], [], [loc(1, 1), loc(2, 1), loc(1, 2)], [],
                     [loc(2, 1), loc(1, 2)], false), Rs, _),
    forall(member(risk(_, _, W), Rs), W =:= 0).

test(breeze_at_entrance_goes_home, [fail]) :-
    % 0.53 to die: not worth it
    findall(loc(X, Y), ( between(1, 8, X), between(1, 8, Y), loc(X, Y) \== loc(1, 1) ), W),
    risk_choice(k(8, 0.1, [loc(1, 1)], [loc(1, 1)], [loc(1, 1)], [], W, true), true, _, _).

test(low_pit_risk_steps) :-
    % (1,2) and (2,1) breezy, (2,2) a known pit: (1,3) and (3,1) have only
    % the prior left
    risk_choice(k(8, 0.1, [loc(1, 1), loc(1, 2), loc(2, 1)], [loc(1, 2), loc(2, 1)],
                  [loc(1, 1), loc(1, 2), loc(2, 1)], [loc(2, 2)], [], true),
                true, step(L, false), Pd),
    memberchk(L, [loc(1, 3), loc(3, 1)]),
    close_to(Pd, 0.1).

test(shoots_when_the_wumpus_may_be_there) :-
    % stench at (1,1), no breeze: shooting first makes the step safe
    risk_choice(k(8, 0.1, [loc(1, 1)], [], [loc(1, 1), loc(2, 1), loc(1, 2)], [],
                  [loc(2, 1), loc(1, 2)], true),
                true, step(L, Shoot), Pd),
    memberchk(L, [loc(2, 1), loc(1, 2)]),
    Shoot == true,
    Pd =:= 0.

test(no_arrow_half_chance_goes_home, [fail]) :-
    risk_choice(k(8, 0.1, [loc(1, 1)], [], [loc(1, 1), loc(2, 1), loc(1, 2)], [],
                  [loc(2, 1), loc(1, 2)], true),
                false, _, _).

test(stench_and_breeze_at_entrance_both_deadly) :-
    % a pit and the Wumpus share (2,1) and (1,2), never the same square:
    % one holds the pit, the other the Wumpus (the worlds with two pits
    % leave the Wumpus nowhere)
    frontier_risks(k(8, 0.1, [loc(1, 1)], [loc(1, 1)], [loc(1, 1)], [],
                     [loc(2, 1), loc(1, 2)], true), Rs, _),
    Rs = [risk(loc(1, 2), A, B), risk(loc(2, 1), C, D)],
    close_to(A, 0.5), close_to(B, 0.5), close_to(C, 0.5), close_to(D, 0.5).

test(wumpus_candidate_in_a_breeze_group) :-
    % (2,1) breezy and smelly, (1,1) neither; the projector left a far
    % candidate (5,5) too: by hand, with q = 0.9, the worlds weigh
    % {pit (3,1)} 0.09 (0.9 * 2 + 0.1), {pit (2,2)} as much, both 0.01 * 0.9:
    % P(pit (3,1)) = 0.18 / 0.351, P(Wumpus (3,1)) = 0.09 / 0.351
    K = k(8, 0.1, [loc(1, 1), loc(2, 1)], [loc(2, 1)], [loc(1, 1), loc(2, 1), loc(1, 2)], [],
          [loc(3, 1), loc(2, 2), loc(5, 5)], true),
    frontier_risks(K, Rs, _),
    memberchk(risk(loc(3, 1), PP, PW), Rs),
    close_to(PP, 0.18 / 0.351), close_to(PW, 0.09 / 0.351),
    joint_matches_brute(K, [loc(3, 1), loc(2, 2), loc(5, 5)], [[loc(3, 1), loc(2, 2)]],
                        [loc(3, 1), loc(2, 2), loc(5, 5)], 0.1).

test(joint_chain_matches_brute_force) :-
    % a row of breezy visited squares (3,2) certain to hold a pit, a
    % Wumpus candidate all the same (and so impossible for it), with a
    % known-free candidate (1,3) and an unconstrained one (6,6)
    Free = [loc(1, 1), loc(2, 1), loc(3, 1), loc(4, 1), loc(1, 3)],
    K = k(8, 0.2, [loc(1, 1), loc(2, 1), loc(3, 1), loc(4, 1)], [loc(1, 1), loc(2, 1), loc(3, 1), loc(4, 1)],
          Free, [], [loc(3, 2), loc(1, 3), loc(6, 6)], true),
    joint_matches_brute(K, [loc(1, 2), loc(2, 2), loc(3, 2), loc(4, 2), loc(5, 1), loc(6, 6)],
                        [[loc(1, 2)], [loc(2, 2)], [loc(3, 2)], [loc(4, 2), loc(5, 1)]],
                        [loc(3, 2), loc(1, 3), loc(6, 6)], 0.2).

test(two_groups_share_the_wumpus) :-
    % two breeze groups far apart, a candidate in each and one known free
    Free = [loc(1, 1), loc(2, 1), loc(1, 2), loc(6, 1), loc(5, 1)],
    K = k(8, 0.1, [loc(1, 1), loc(2, 1), loc(6, 1)],
          [loc(2, 1), loc(6, 1)], Free, [], [loc(3, 1), loc(7, 1), loc(1, 2)], true),
    joint_matches_brute(K, [loc(3, 1), loc(2, 2), loc(7, 1), loc(6, 2)],
                        [[loc(2, 2), loc(3, 1)], [loc(6, 2), loc(7, 1)]],
                        [loc(3, 1), loc(7, 1), loc(1, 2)], 0.1).

:- end_tests(wumpus_risk).
