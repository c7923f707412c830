/*  The domain of KnowLang (see main_swi.pl): a robot on a line of squares
    1-5 smells a treasure on the squares next to it; the treasure is on
    1, 3, 4 or 5.
*/
square(N) :- domain(N, [1,2,3,4,5]).
near(X, Y) :- Y is X + 1 ; Y is X - 1.

cache(_) :- fail.

fun_fluent(pos).
initially(pos, 2).
causes(right, pos, P, P is pos + 1).

fun_fluent(treasure).
initially(treasure, V) :- square(V), V \= 2.

prim_action(right).
poss(right, neg(pos = 5)).
prim_action(smell).
poss(smell, true).
senses(smell).
% The value rejected is the law's fourth argument, Y: a smell (1) rules
% out the squares not next to the robot, no smell (0) those next to it.
rejects(smell, 1, treasure, Y, neg(near(pos, Y))).
rejects(smell, 0, treasure, Y, near(pos, Y)).
:- dynamic settles/5.             % no sensing settles a value here
prim_action(note(_)).
poss(note(_), true).

% The possible places, at the current history (holds/2 is "possibly
% true" under eval_know) and in the current database (currently/2).
possible_places(L) :- now(H), findall(V, holds(treasure = V, H), L0), sort(L0, L).
initial_places(L) :- findall(V, currently(treasure, V), L0), sort(L0, L).

proc(main, mainControl(N)) :- controller(N), !.
proc(main, mainControl(1)).

proc(mainControl(1),
     [ pi(l, [?(initial_places(l)), note(initially(l))]),
       smell,
       pi(l, [?(possible_places(l)), note(possible(l))]),
       right, right,
       smell,
       pi(l, [?(possible_places(l)), note(possible(l))]),
       if(treasure = 1, note(found(1)), note(unsure)) ]).
