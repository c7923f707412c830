/*  The domain of EvalLang (see main_swi.pl): an elevator on floors 1-4
    and a small map of places a-d.
*/
fl([1,2,3,4]).
floor(N) :- domain(N, fl).          % domain/2 of the evaluator
place(P) :- domain(P, [a,b,c,d]).

cache(_) :- fail.

fun_fluent(pos).
initially(pos, 1).
causes_val(up,   pos, N, N is pos + 1).
causes_val(down, pos, N, N is pos - 1).

rel_fluent(door_open).              % no initial value: false until opened
causes_true(open,  door_open, true).
causes_false(close, door_open, true).

fun_fluent(map).
initially(map, graph([a,b,c,d],
                     [edge(a,b,east), edge(b,a,west), edge(b,c,east),
                      edge(c,b,west), edge(a,d,north), edge(d,a,south)], [])).
fun_fluent(place).
initially(place, a).
causes_val(goto(P), place, P, true).

prim_action(up).
poss(up, and(neg(door_open), neg(pos = 4))).
prim_action(down).
poss(down, and(neg(door_open), neg(pos = 1))).
prim_action(open).
poss(open, true).
prim_action(close).
poss(close, door_open).
prim_action(goto(P)) :- place(P).
poss(goto(P), some(d, getEdge(place, P, d, map))).
prim_action(note(_)).
poss(note(_), true).

% Prolog predicates the controllers call: the current history (now/1),
% a condition at it (holds/2), the current database (currently/2).
floor_now(N) :- now(H), holds(pos = N, H).
initial_floor(N) :- currently(pos, N).
door_seen_open :- now(H), holds(door_open, H).

proc(main, mainControl(N)) :- controller(N), !.
proc(main, mainControl(1)).

proc(mainControl(1),
     [ pi(l, [?(getdomain(fl, l)), note(floors(l))]),
       pi(n, [?(and(floor(n), n > 2)), note(first_above(n))]),
       pi(s, [?(initial_floor(s)), note(initially(s))]),
       up, up,
       pi(n, [?(floor_now(n)), note(now_at(n))]),
       if(door_seen_open, note(seen_open), note(seen_closed)),
       open,
       if(door_seen_open, note(seen_open), note(seen_closed)),
       close,
       pi(p, [?(path_graph_short(place, d, map, 5, p)), note(path(p))]),
       pi(p, [?(path_graph_short(place, c, map, 5, p)), note(path(p))]),
       goto(b),
       pi(p, [?(and(getNode(p, map), neg(getEdge(place, p, _, map)))), note(no_edge_to(p))]),
       note(done) ]).

% A closed-world test on the missing value: the legacy evaluators answer
% neg(door_open) true and door_open false before any open.
proc(mainControl(2),
     [ if(door_open, note(was_open), note(was_closed)),
       while(neg(pos = 3), up),
       down,
       note(done) ]).
