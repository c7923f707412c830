:- module(alpha_star,
          [ pathfind/3,               % +Start, +Goal, -Moves
            pathfind/6,               % +Start, +Goal, +Type, +Limit, -Moves, -Stats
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

pathfind/6 is the planner with a *type*: the application gives, for each
type of planning it uses (CLIMA's `safe(N)`),

  - pathfind_move(+State, -Next, +Type, -Move);
  - pathfind_f_function(+State, +Goal, +Type, +Cost0, -Cost, +Count0,
    -Count, -Estimate): reaching State, whose parent had cost Cost0 and
    count Count0, costs Cost in all and counts Count (what the type
    counts: e.g. the squares on the path that may be unsafe); Estimate is
    what is left to Goal.

Nodes are expanded by least Cost + Estimate (the first queued among
equals), a path never visits a state twice, and with a Limit other than
`inf` only nodes whose count stays below Limit are kept.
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

%!  pathfind(+Start, +Goal, +Type, +Limit, -Moves, -Stats) is semidet.
%
%   Moves is a plan, in execution order, from Start to a state that
%   unifies with Goal, of least cost for planning type Type (see the
%   module comment) and with every node's count below Limit (`inf`: no
%   limit). Stats is `[[totalcost, C], [stacksize, N], [termvalue, Q]]`:
%   the plan's cost, its count and the number of nodes still queued.
%   Fails when no such plan exists.
pathfind(Start, Goal, Type, Limit, Moves, Stats) :-
    user:pathfind_f_function(Start, Goal, Type, 0, _, 0, _, F0),
    singleton_heap(Open, F0-0, typed(Start, 0, 0, [], [Start])),
    empty_assoc(Seen0),
    put_assoc(Start, Seen0, F0, Seen),
    typed_search(Open, Seen, 1, Goal, Type, Limit, Node, Left),
    Node = typed(_, Cost, Count, Reversed, _),
    reverse(Reversed, Moves),
    Stats = [[totalcost, Cost], [stacksize, Count], [termvalue, Left]].

typed_search(Open0, Seen0, Seq0, Goal, Type, Limit, Found, Left) :-
    get_from_heap(Open0, _, Node, Open1),
    Node = typed(State, _, _, _, _),
    (   State = Goal
    ->  Found = Node,
        heap_size(Open1, Left)
    ;   typed_children(Node, Goal, Type, Limit, Children),
        queue_children(Children, Seen0, Seen1, Seq0, Seq1, Open1, Open2),
        typed_search(Open2, Seen1, Seq1, Goal, Type, Limit, Found, Left)
    ).

typed_children(typed(State, Cost0, Count0, Path, Visited), Goal, Type, Limit, Children) :-
    findall(V-typed(Next, Cost, Count, [Move|Path], [Next|Visited]),
            ( user:pathfind_move(State, Next, Type, Move),
              \+ memberchk(Next, Visited),
              user:pathfind_f_function(Next, Goal, Type, Cost0, Cost, Count0, Count, Estimate),
              ( Limit == inf -> true ; Count < Limit ),
              V is Cost + Estimate ),
            Children).

% A child is queued unless a node for its state was queued already with a
% value at most its own (that one is expanded first and does as well).
queue_children([], Seen, Seen, Seq, Seq, Open, Open).
queue_children([V-Node|Nodes], Seen0, Seen, Seq0, Seq, Open0, Open) :-
    Node = typed(State, _, _, _, _),
    (   get_assoc(State, Seen0, V0),
        V0 =< V
    ->  queue_children(Nodes, Seen0, Seen, Seq0, Seq, Open0, Open)
    ;   put_assoc(State, Seen0, V, Seen1),
        add_to_heap(Open0, V-Seq0, Node, Open1),
        Seq1 is Seq0 + 1,
        queue_children(Nodes, Seen1, Seen, Seq1, Seq, Open1, Open)
    ).
