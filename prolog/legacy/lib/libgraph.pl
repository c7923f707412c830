:- module(libgraph,
          [ getNode/2,                % ?N, +G
            getEdge/4,                % ?X, ?Y, ?A, +G
            getNEdge/4,               % ?X, ?Y, ?A, +G
            add_node/3,               % +N, +G, -G1
            add_edge/3,               % +E, +G, -G1
            add_edges/3,              % +Es, +G, -G1
            add_nedge/3,              % +E, +G, -G1
            add_nedges/3,             % +Es, +G, -G1
            remove_node/3,            % +N, +G, -G1
            remove_edges/3,           % +Es, +G, -G1
            remove_nedges/3,          % +Es, +G, -G1
            combine_nodes/4,          % +N1, +N2, +G, -G1
            path_graph/5,             % +X, +Y, +G, ?L, -P
            path_graph_short/5,       % +X, +Y, +G, +Limit, -P
            sub_graph/3               % +G1, +G2, -Map
          ]).
/** <module> Graphs as terms (the legacy library(libgraph))

Applications of the 2002-2015 system (the Delivery robot) keep maps as
fluent values and load this library with `:- use_module(library(libgraph))`
(the legacy lib/ was a library directory). A graph is a term

  - graph(Nodes, Edges), or
  - graph(Nodes, Edges, NEdges): a map known only in part,

where Nodes is a list of nodes, Edges a list of `edge(From, To, Annot)`
(Annot is anything: a direction, a cost) and NEdges lists edges known
*not* to be there. A graph/2 term has no known non-edges. Operations keep
the form they are given. A path is the list of the nodes it visits, from
its start to its end; its length is its number of edges.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).

                 /*******************************
                 *            QUERIES           *
                 *******************************/

%!  getNode(?N, +G) is nondet.
%   N is a node of graph G.
getNode(N, G) :-
    graph_parts(G, Nodes, _, _),
    member(N, Nodes).

%!  getEdge(?X, ?Y, ?A, +G) is nondet.
%   G has an edge from X to Y annotated A.
getEdge(X, Y, A, G) :-
    graph_parts(G, _, Edges, _),
    member(edge(X, Y, A), Edges).

%!  getNEdge(?X, ?Y, ?A, +G) is nondet.
%   G records that there is no edge from X to Y annotated A.
getNEdge(X, Y, A, G) :-
    graph_parts(G, _, _, NEdges),
    member(edge(X, Y, A), NEdges).

graph_parts(graph(Nodes, Edges), Nodes, Edges, []).
graph_parts(graph(Nodes, Edges, NEdges), Nodes, Edges, NEdges).

% rebuild(+G, +Nodes, +Edges, +NEdges, -G1): G1 has G's form.
rebuild(graph(_, _), Nodes, Edges, _, graph(Nodes, Edges)).
rebuild(graph(_, _, _), Nodes, Edges, NEdges, graph(Nodes, Edges, NEdges)).

                 /*******************************
                 *           CHANGES            *
                 *******************************/

%!  add_node(+N, +G, -G1) is det.
%   G1 is G with node N added (first).
add_node(N, G, G1) :-
    graph_parts(G, Nodes, Edges, NEdges),
    rebuild(G, [N|Nodes], Edges, NEdges, G1).

%!  add_edge(+E, +G, -G1) is det.
%   G1 is G with edge E (`edge(X, Y, A)`) added (first).
add_edge(E, G, G1) :-
    graph_parts(G, Nodes, Edges, NEdges),
    rebuild(G, Nodes, [E|Edges], NEdges, G1).

%!  add_edges(+Es, +G, -G1) is det.
%   G1 is G with each edge of Es that G does not have added, in order.
add_edges(Es, G, G1) :-
    foldl(add_new_edge, Es, G, G1).

add_new_edge(edge(X, Y, A), G0, G) :-
    (   getEdge(X0, Y0, A0, G0),
        edge(X0, Y0, A0) == edge(X, Y, A)
    ->  G = G0
    ;   add_edge(edge(X, Y, A), G0, G)
    ).

%!  add_nedge(+E, +G, -G1) is det.
%   G1 is G (a graph/3) recording that edge E is not there.
add_nedge(E, G, G1) :-
    graph_parts(G, Nodes, Edges, NEdges),
    G = graph(_, _, _),
    rebuild(G, Nodes, Edges, [E|NEdges], G1).

%!  add_nedges(+Es, +G, -G1) is det.
%   G1 is G with each non-edge of Es that G does not record, in order.
add_nedges(Es, G, G1) :-
    foldl(add_new_nedge, Es, G, G1).

add_new_nedge(edge(X, Y, A), G0, G) :-
    (   getNEdge(X0, Y0, A0, G0),
        edge(X0, Y0, A0) == edge(X, Y, A)
    ->  G = G0
    ;   add_nedge(edge(X, Y, A), G0, G)
    ).

%!  remove_node(+N, +G, -G1) is det.
%   G1 is G without node N and without every edge and non-edge from or to N.
remove_node(N, G, G1) :-
    graph_parts(G, Nodes, Edges, NEdges),
    exclude(==(N), Nodes, Nodes1),
    exclude(touches(N), Edges, Edges1),
    exclude(touches(N), NEdges, NEdges1),
    rebuild(G, Nodes1, Edges1, NEdges1, G1).

touches(N, edge(X, Y, _)) :-
    ( X == N ; Y == N ),
    !.

%!  remove_edges(+Es, +G, -G1) is det.
%   G1 is G without the edges that match (are instances of) an element
%   of Es: `edge(n, _, _)` removes every edge from n.
remove_edges(Es, G, G1) :-
    graph_parts(G, Nodes, Edges, NEdges),
    exclude(matches_any(Es), Edges, Edges1),
    rebuild(G, Nodes, Edges1, NEdges, G1).

%!  remove_nedges(+Es, +G, -G1) is det.
%   As remove_edges/3, for the non-edges.
remove_nedges(Es, G, G1) :-
    graph_parts(G, Nodes, Edges, NEdges),
    exclude(matches_any(Es), NEdges, NEdges1),
    rebuild(G, Nodes, Edges, NEdges1, G1).

matches_any(Patterns, E) :-
    member(P, Patterns),
    subsumes_term(P, E),
    !.

%!  combine_nodes(+N1, +N2, +G, -G1) is det.
%
%   G1 is G with node N1 merged into N2 (they were found to be the same
%   place): N1 is gone, and each of its edges and non-edges is one of N2
%   (added when N2 does not have it already).
combine_nodes(N1, N2, G, G1) :-
    findall(edge(N2, Y, A), getEdge(N1, Y, A, G), Out),
    findall(edge(X, N2, A), getEdge(X, N1, A, G), In),
    findall(edge(N2, Y, A), getNEdge(N1, Y, A, G), NOut),
    findall(edge(X, N2, A), getNEdge(X, N1, A, G), NIn),
    remove_node(N1, G, G2),
    append(Out, In, Es0),
    maplist(rename_self(N1, N2), Es0, Es),
    add_edges(Es, G2, G3),
    (   G3 = graph(_, _, _)
    ->  append(NOut, NIn, NEs0),
        maplist(rename_self(N1, N2), NEs0, NEs),
        add_nedges(NEs, G3, G1)
    ;   G1 = G3
    ).

% An edge from N1 to itself becomes one from N2 to itself.
rename_self(N1, N2, edge(X, Y, A), edge(X1, Y1, A)) :-
    ( X == N1 -> X1 = N2 ; X1 = X ),
    ( Y == N1 -> Y1 = N2 ; Y1 = Y ).

                 /*******************************
                 *            PATHS             *
                 *******************************/

%!  path_graph(+X, +Y, +G, ?L, -P) is nondet.
%
%   P is a path of L edges in G from X to Y that visits no node twice
%   (`[X, ..., Y]`), following the edges in their direction. With L
%   unbound, paths of every length, shortest first.
path_graph(X, Y, G, L, P) :-
    graph_parts(G, _, Edges, _),
    (   var(L)
    ->  graph_parts(G, Nodes, _, _),
        length(Nodes, Max),
        between(0, Max, L)
    ;   true
    ),
    walk(L, X, Y, Edges, [X], P).

walk(0, X, Y, _, _, [X]) :-
    !,
    X = Y.
walk(L, X, Y, Edges, Seen, [X|P]) :-
    member(edge(X0, Z, _), Edges),
    X0 == X,
    \+ memberchk(Z, Seen),
    L1 is L - 1,
    walk(L1, Z, Y, Edges, [Z|Seen], P).

%!  path_graph_short(+X, +Y, +G, +Limit, -P) is nondet.
%
%   P is a shortest path in G from X to Y of at most Limit edges; on
%   backtracking, the other paths by increasing length. Fails when Y
%   cannot be reached from X in Limit edges.
path_graph_short(X, Y, G, Limit, P) :-
    between(0, Limit, L),
    path_graph(X, Y, G, L, P).

                 /*******************************
                 *           SUBGRAPHS          *
                 *******************************/

%!  sub_graph(+G1, +G2, -Map) is nondet.
%
%   The (possibly incomplete) graph G2 is found inside graph G1 under
%   Map: a list of `(X, N)`, one per node N of G2 (in G2's order), X the
%   node of G1 it stands for, such that every edge of G2 is, between the
%   nodes it maps to and with its annotation, an edge of G1, and no
%   non-edge of G2 is. One solution per mapping.
sub_graph(G1, G2, Map) :-
    graph_parts(G1, _, Edges1, _),
    graph_parts(G2, Nodes2, Edges2, NEdges2),
    length(Nodes2, N),
    length(Vars, N),
    pairs_keys_values(Pairs, Nodes2, Vars),
    maplist(abstract_edge(Pairs), Edges2, AEdges),
    maplist(abstract_edge(Pairs), NEdges2, ANEdges),
    maplist(edge_in(Edges1), AEdges),
    \+ ( member(E, ANEdges), member(E, Edges1) ),
    maplist(map_entry, Pairs, Map).

edge_in(Edges, E) :-
    member(E, Edges).

abstract_edge(Pairs, edge(X, Y, A), edge(X1, Y1, A)) :-
    abstract_node(Pairs, X, X1),
    abstract_node(Pairs, Y, Y1).

abstract_node(Pairs, N, V) :-
    (   member(N0-V0, Pairs),
        N0 == N
    ->  V = V0
    ;   V = N
    ).

map_entry(N-X, (X, N)).
