/*  Search: search/1,2, searchn/2, commit.
    Included by transfinal.pl (module transfinal).

    search(E) finds, offline, a complete execution of E (depth-first, final
    before trans, like the cycle), takes its first step and then follows
    the path found: follow(E, Done, K, Rest, P0) where E is the program at
    the current point of the path, Done the K entries the path has added to
    the history since the search (most recent first), Rest the remaining
    steps c(E_i, Added_i), and P0 the history position (projector's
    history_position/2) when the search was made. Positions count rolled
    actions too, so the path survives rolling. When the real history is
    not the one the path expects (an exogenous action, a sensing outcome,
    a dropped sim/wait), the search is made again from the current point.
*/

construct(search(_)).
construct(search(_, _)).
construct(searchn(_, _)).
construct(follow(_, _, _, _, _)).
construct(commit).

trans_c(search(E), H, E1, H1) :-
    search_step(E, H, E1, H1).
final_c(search(E), H) :-
    final(E, H).

trans_c(search(E, _Msg), H, E1, H1) :-
    search_step(E, H, E1, H1).
final_c(search(E, _), H) :-
    final(E, H).

trans_c(searchn(E, Opts), H, E1, H1) :-
    must_be(list, Opts),
    search_step(E, H, E1, H1).
final_c(searchn(E, _), H) :-
    final(E, H).

trans_c(follow(E, Done, K, Rest, P0), H, E1, H1) :-
    (   on_path(H, Done, K, P0)
    ->  Rest = [c(En, Added)|Rest1],
        append(Added, H, H1),
        append(Added, Done, Done1),
        length(Added, N),
        K1 is K + N,
        E1 = follow(En, Done1, K1, Rest1, P0)
    ;   search_step(E, H, E1, H1)
    ).
final_c(follow(E, Done, K, Rest, P0), H) :-
    (   on_path(H, Done, K, P0)
    ->  Rest == []
    ;   final(E, H)
    ).

% commit: a step without action; inside a search, no backtracking to
% before it.
trans_c(commit, H, [], H) :-
    b_setval('$search_commit', true).

search_step(E, H, follow(E1, Added, K, Rest, P0), H1) :-
    once(plan(E, H, [c(E1, Added)|Rest])),
    history_position(H, P0),
    length(Added, K),
    append(Added, H, H1).

on_path(H, Done, K, P0) :-
    history_position(H, P),
    P =:= P0 + K,
    same_front(H, Done).

% The entries H still has (rolling may have dropped older ones) are those
% the path added.
same_front([], _) :- !.
same_front(_, []) :- !.
same_front([A|H], [B|D]) :-
    A =@= B,
    same_front(H, D).

% plan(+E, +H, -Steps): Steps is a complete execution of E from H with at
% least one step: a list of c(E_i, Added_i).
plan(E, H, Steps) :-
    catch(first_step(E, H, Steps), search_commit(E1, H1, Rev), committed(E1, H1, Rev, Steps)).

first_step(E, H, Steps) :-
    step(E, H, [], Steps).

committed(E, H, Rev, Steps) :-
    catch(path(E, H, Rev, Steps), search_commit(E1, H1, Rev1), committed(E1, H1, Rev1, Steps)).

path(E, H, Rev, Steps) :-
    final(E, H),
    reverse(Rev, Steps).
path(E, H, Rev, Steps) :-
    step(E, H, Rev, Steps).

step(E, H, Rev, Steps) :-
    b_setval('$search_commit', false),
    trans(E, H, E1, H1),
    added(H, H1, Added),
    Rev1 = [c(E1, Added)|Rev],
    (   b_getval('$search_commit', true)
    ->  throw(search_commit(E1, H1, Rev1))
    ;   path(E1, H1, Rev1, Steps)
    ).

added(H, H1, []) :-
    same_term(H, H1),
    !.
added(H, [A|H0], [A]) :-
    same_term(H0, H),
    !.
added(H, H1, []) :-
    H1 == H,
    !.
added(_, [A|_], [A]).
