/*  plunit tests for prolog/legacy/lib/libgraph.pl, our library(libgraph):
    graphs as terms graph(Nodes, Edges[, NEdges]), paths, subgraphs, and
    loading it as library(libgraph) from a legacy main file.
*/
:- use_module(library(plunit)).
:- use_module('../../../prolog/legacy/lib/libgraph').

% a - b - c in a line (both ways), d north of a (one way only), and the
% knowledge that there is no edge from c to d.
g(graph([a, b, c, d],
        [edge(a, b, east), edge(b, a, west), edge(b, c, east), edge(c, b, west),
         edge(a, d, north)],
        [edge(c, d, north)])).
g2(graph([a, b], [edge(a, b, east)])).

:- begin_tests(libgraph).

test(get_node, [all(N == [a, b, c, d])]) :- g(G), getNode(N, G).
test(get_node_graph2, [all(N == [a, b])]) :- g2(G), getNode(N, G).
test(get_edge, [all(A == [east])]) :- g(G), getEdge(a, b, A, G).
test(get_nedge) :- g(G), getNEdge(c, d, north, G), \+ getNEdge(a, b, _, G).
test(graph2_has_no_nedges, [fail]) :- g2(G), getNEdge(_, _, _, G).
test(add_node, [true(G1 == graph([z, a, b], [edge(a, b, east)]))]) :- g2(G), add_node(z, G, G1).
test(add_edge_keeps_form, [true(G1 == graph([a, b], [edge(b, a, west), edge(a, b, east)]))]) :-
    g2(G), add_edge(edge(b, a, west), G, G1).
test(add_edges_skips_known, [true(Es == [edge(b, a, west), edge(a, b, east)])]) :-
    g2(G), add_edges([edge(a, b, east), edge(b, a, west)], G, graph(_, Es)).
test(add_nedge, [true(NEs == [edge(a, c, up), edge(c, d, north)])]) :-
    g(G), add_nedges([edge(a, c, up), edge(c, d, north)], G, graph(_, _, NEs)).
test(remove_node, [true(G1 == graph([a, c, d], [edge(a, d, north)], [edge(c, d, north)]))]) :-
    g(G), remove_node(b, G, G1).
test(remove_edges_pattern, [true(Es == [edge(b, a, west), edge(c, b, west), edge(a, d, north)])]) :-
    g(G), remove_edges([edge(_, _, east)], G, graph(_, Es, _)).
test(combine_nodes, [true(G1 == graph([a, b, c], [edge(a, c, north), edge(a, b, east), edge(b, a, west), edge(b, c, east), edge(c, b, west)], [edge(c, c, north)]))]) :-
    g(G), combine_nodes(d, c, G, G1).
test(path_of_length, [all(P == [[a, b, c]])]) :- g(G), path_graph(a, c, G, 2, P).
test(path_follows_direction, [fail]) :- g(G), path_graph(d, a, G, _, _).
test(path_to_itself, [true(P == [a])]) :- g(G), once(path_graph_short(a, a, G, 3, P)).
test(shortest_first, [true(P == [a, d])]) :- g(G), once(path_graph_short(a, d, G, 5, P)).
test(shortest_then_longer, [true(Ps == [[c, b, a, d]])]) :-
    g(G), findall(P, path_graph_short(c, d, G, 5, P), Ps).
test(limit, [fail]) :- g(G), path_graph_short(c, d, G, 2, _).
% The Delivery robot's use: a partial map found inside the real one,
% the mapping from its nodes to the real ones.
test(sub_graph_mapping, [all(M == [[(a, x), (b, y)], [(b, x), (c, y)]])]) :-
    g(G), sub_graph(G, graph([x, y], [edge(x, y, east)], []), M).
% No edge north from x: a (with its edge north) is no x.
test(sub_graph_nedge_excludes, [all(M == [[(b, x), (c, y)]])]) :-
    g(G), sub_graph(G, graph([x, y, z], [edge(x, y, east)], [edge(x, z, north)]), M0),
    M0 = [P1, P2, _], M = [P1, P2].
test(sub_graph_none, [fail]) :- g(G), sub_graph(G, graph([x, y], [edge(x, y, south)]), _).

:- end_tests(libgraph).
