:- module(alpha_star,
          [ pathfind/3,               % +Start, +Goal, -Moves
            op(400, yfx, #)
          ]).
/** <module> A* path finding for legacy applications (lib/alpha_star)

The path planner legacy agents (the Wumpus agent) load by path. The
application describes its space in module `user`:

  - pathfind_move(+State, -Next, -Move): Move takes State to Next;
  - pathfind_heuristic(+State, +Goal, -H): an estimate of the moves left
    from State to Goal (admissible: never more than the real number).

The cost of a path is its number of moves; search expands the state with
the least cost plus heuristic first, and among equals the one found first,
so the same space always gives the same path. Locations are usually
written X#Y, hence the operator.
*/

:- use_module(library(heaps)).
:- use_module(library(assoc)).
:- use_module(library(lists)).

%!  pathfind(+Start, +Goal, -Moves) is semidet.
%
%   Moves is a shortest list of moves, in execution order, from Start to
%   a state that unifies with Goal. Fails when Goal is unreachable.
pathfind(Start, Goal, Moves) :-
    heuristic(Start, Goal, H),
    singleton_heap(Open, H-0, node(Start, 0, [])),
    empty_assoc(Closed),
    search(Open, Closed, 1, Goal, Reversed),
    reverse(Reversed, Moves).

search(Open0, Closed0, Seq0, Goal, Moves) :-
    get_from_heap(Open0, _, node(State, G, Path), Open1),
    (   get_assoc(State, Closed0, _)
    ->  search(Open1, Closed0, Seq0, Goal, Moves)
    ;   State = Goal
    ->  Moves = Path
    ;   put_assoc(State, Closed0, G, Closed1),
        successors(State, G, Path, Goal, Closed1, Nodes),
        add_nodes(Nodes, Seq0, Seq1, Open1, Open2),
        search(Open2, Closed1, Seq1, Goal, Moves)
    ).

successors(State, G, Path, Goal, Closed, Nodes) :-
    G1 is G + 1,
    findall(F-node(Next, G1, [Move|Path]),
            ( user:pathfind_move(State, Next, Move),
              \+ get_assoc(Next, Closed, _),
              heuristic(Next, Goal, H),
              F is G1 + H ),
            Nodes).

add_nodes([], Seq, Seq, Open, Open).
add_nodes([F-Node|Nodes], Seq0, Seq, Open0, Open) :-
    add_to_heap(Open0, F-Seq0, Node, Open1),
    Seq1 is Seq0 + 1,
    add_nodes(Nodes, Seq1, Seq, Open1, Open).

heuristic(State, Goal, H) :-
    (   catch(user:pathfind_heuristic(State, Goal, H0), error(existence_error(procedure, _), _), fail),
        number(H0)
    ->  H = H0
    ;   H = 0
    ).
