/*  The elevator for the vanilla interpreter (2002-2015,
    Interpreters/indigolog-vanilla_swi.pl): one file with the domain, the
    program, and the file's own execute/2 and exog_occurs/1, which stand
    for the building. Written for indigologd's tests.

    The car starts at floor 3; the buttons of floors 2 and 5 are lit and
    so, the car finds out with look(4), is that of floor 4. Someone calls
    from floor 1 once the car has done five actions.

    run: ?- indigolog(control).
*/

:- ['../../Interpreters/indigolog-vanilla_swi'].

fl(N) :- member(N, [1, 2, 3, 4, 5, 6]).

prim_fluent(floor).
prim_fluent(light(N)) :- fl(N).

prim_action(up).
prim_action(down).
prim_action(open).
prim_action(close).
prim_action(off(N)) :- fl(N).
prim_action(look(N)) :- fl(N).
exog_action(on(N)) :- fl(N).

poss(up, floor < 6).
poss(down, floor > 1).
poss(open, true).
poss(close, true).
poss(off(N), and(floor = N, light(N) = on)).
poss(look(_), true).
poss(on(_), true).

causes_val(up, floor, N, N is floor + 1).
causes_val(down, floor, N, N is floor - 1).
causes_val(off(N), light(N), off, true).
causes_val(on(N), light(N), on, true).

senses(look(N), light(N)).

initially(floor, 3).
initially(light(N), on) :- member(N, [2, 5]).
initially(light(N), off) :- fl(N), \+ member(N, [2, 5]).

proc(go_floor(N), while(neg(floor = N), if(floor < N, up, down))).
proc(serve(N), [go_floor(N), open, off(N), close]).
proc(serve_lowest, pi(n, fl, [?(light(n) = on), serve(n)])).

proc(control, [look(4),
            while(some(n, fl, light(n) = on), serve_lowest),
            go_floor(1), open]).

% The building: what the car's actions do and what it sees.
:- dynamic done/1, called/0.
done(0).

lit_in_building(4).

execute(A, Sr) :-
    retract(done(N)),
    N1 is N + 1,
    assert(done(N1)),
    write('Executing action: '), write(A), nl,
    reading(A, Sr).

reading(look(N), on) :- lit_in_building(N), !.
reading(look(_), off) :- !.
reading(_, 0).

exog_occurs(on(1)) :- done(5), \+ called, !, assert(called).
exog_occurs(_) :- fail.
