/*  The journal's snapshots (prolog/daemon/run_snapshot.pl): the rolled
    database of the bat and know projectors, the application's dynamic
    predicates in user and the program and history come back as they were,
    after the database was reset as a resumed run resets it; a state that
    cannot be read back from text is refused, not saved wrong.
*/
:- use_module(library(plunit)).
:- use_module('../../../prolog/eval/projector').
:- use_module('../../../prolog/daemon/run_snapshot').
:- use_module('../../../prolog/eval/know', []).
:- ensure_loaded('../eval/bat_domain').

:- dynamic user:visited/1.
:- dynamic user:memo/2.
user:visited(start).

% The state of the run at H after rolling it all into the database.
rolled(H) :-
    set_roll_policy(roll(0, 0, 0)),
    initializeDB,
    roll_db(H, []).

:- begin_tests(run_snapshot, [cleanup(set_roll_policy(default))]).

% A snapshot of another format is refused with a reason, not half restored.
test(other_format_refused, [throws(error(format(Message), _))]) :-
    restore_snapshot("indigologd_snapshot(1,[],[],[],[])", _, _),
    sub_atom(Message, _, _, _, 'format 1').

test(bat_database_comes_back, [true(Values == [3, kitchen, true])]) :-
    rolled([move(r1, kitchen), tick, pick(box), tick, tick]),
    snapshot_text(prog(while(count < 9, tick)), [], ok(Text)),
    initializeDB,
    \+ eval(count = 3, [], true),
    restore_snapshot(Text, Program, History),
    Program == prog(while(count < 9, tick)),
    History == [],
    eval(C = count, [], true),
    eval(P = pos(r1), [], true),
    ( eval(holding(box), [], true) -> B = true ; B = false ),
    Values = [C, P, B].

% The bat keeps rolled values and executed actions in tries
% (run_snapshot:state_term/3): they come back, the order of the executed
% actions too, and actions rolled after the restore are newer.
test(bat_stores_come_back, [true(Moves-Tick == [b, a, c]-true)]) :-
    rolled([move(r1, a), move(r1, c), tick, move(r1, b), move(r1, a)]),
    snapshot_text(p, [], ok(Text)),
    initializeDB,
    \+ eval(haveExecuted(tick), [], true),
    restore_snapshot(Text, _, _),
    roll_db([move(r1, b)], []),
    findall(P, eval(haveExecuted(move(r1, P)), [], true), Moves),
    ( eval(haveExecuted(tick), [], true) -> Tick = true ; Tick = false ),
    eval(pos(r1) = b, [], true).

test(rolled_count_comes_back, [true(Position == 5)]) :-
    rolled([tick, tick, tick, tick, tick]),
    snapshot_text(p, [], ok(Text)),
    initializeDB,
    restore_snapshot(Text, _, _),
    history_position([], Position).

test(sharing_between_program_and_history_is_kept) :-
    rolled([]),
    snapshot_text(pi(X, [move(r1, X)]), [move(r2, X)], ok(Text)),
    restore_snapshot(Text, pi(Y, [move(r1, Z)]), [move(r2, W)]),
    var(Y), Y == Z, Z == W.

test(user_dynamic_predicates_come_back, [true(All == [start, hall])]) :-
    rolled([]),
    assertz(user:visited(hall)),
    assertz(user:(memo(X, Y) :- Y is X * 2)),
    snapshot_text(p, [], ok(Text)),
    retractall(user:visited(_)),
    retractall(user:memo(_, _)),
    assertz(user:visited(elsewhere)),
    restore_snapshot(Text, _, _),
    findall(V, user:visited(V), All),
    user:memo(4, Eight),
    Eight == 8,
    retract(user:visited(hall)),
    retractall(user:memo(_, _)).

% know's possible values (its own domains are tested in test_know.pl):
% what its database holds, changed, comes back.
test(know_database_comes_back, [true(Values == [[kitchen, hall]])]) :-
    rolled([]),
    retractall(know:db_pv(_, _, _)),
    assertz(know:db_pv(7, pos(r1), [kitchen, hall])),
    snapshot_text(p, [], ok(Text)),
    retractall(know:db_pv(_, _, _)),
    restore_snapshot(Text, _, _),
    findall(Vs, know:db_pv(7, pos(r1), Vs), Values),
    retractall(know:db_pv(_, _, _)).

test(a_stream_is_refused, [true(Reason \== '')]) :-
    rolled([]),
    current_output(Stream),
    snapshot_text(write_to(Stream), [], refused(Reason)).

test(an_attributed_variable_is_refused) :-
    rolled([]),
    freeze(X, true),
    snapshot_text(p(X), [], refused(_)).

test(a_module_can_refuse, [cleanup(retractall(run_snapshot:refuses(_)))]) :-
    rolled([]),
    assertz(run_snapshot:refuses('kept elsewhere')),
    snapshot_text(p, [], refused('kept elsewhere')).

test(not_a_snapshot, [error(domain_error(indigologd_snapshot, _))]) :-
    restore_snapshot("something(else)", _, _).

:- end_tests(run_snapshot).
