:- module(run_snapshot,
          [ snapshot_text/3,          % +Program, +History, -Result
            restore_snapshot/3        % +Text, -Program, -History
          ]).
/** <module> The state of a run as one term, for the journal's compaction

A journal (`--journal`, docs/journal.md) that kept every step since the
run's start would grow without bound on a long run. From time to time the
cycle writes a snapshot instead: the remaining program, the history the
projector still keeps (the rest is rolled into its database), and the
database itself; the journal then holds the snapshot and what came after
it, and a resume starts from the snapshot rather than from the beginning.

What the database is, is said by the modules that keep it, through the
multifile hooks below: each names the dynamic predicates and the flags
that change while a program runs (state_predicate/1, state_flag/1), and
the state kept elsewhere (a trie), as a term to save and to put back
(state_term/3). Caches
are left out: a resumed run starts with them empty, as a new run does.
The dynamic predicates of `user` (the application's own, changed by its
code with assert/retract) are always part of it, but not the multifile
ones (hooks of the system and of libraries, which the loaded files make
again).

A state that cannot be written as text and read back the same (a stream,
a clause reference, an attributed variable, a cyclic term), or a module
that says its state lives elsewhere (refuses/1: a Prolog agent's thread),
makes snapshot_text/3 answer refused(Reason): the cycle then keeps the
whole run in the journal, as before.
*/

:- use_module(library(apply)).
:- use_module(library(lists)).

:- multifile
    state_predicate/1,            % Module:Name/Arity
    state_flag/1,                 % Key of a flag (get_flag/2)
    state_term/3,                 % Name, :Save, :Restore
    refuses/1.                    % Reason: this state cannot be saved
:- dynamic refuses/1.             % also asserted while a run lasts

%!  state_predicate(?PI) is nondet.
%
%   Hook. PI (Module:Name/Arity) is a dynamic predicate whose clauses are
%   part of a run's state.

%!  state_flag(?Key) is nondet.
%
%   Hook. The flag Key (get_flag/2) is part of a run's state.

%!  state_term(?Name, :Save, :Restore) is nondet.
%
%   Hook. Part of a run's state is kept outside dynamic predicates and
%   flags (a trie): call(Save, Term) gives it as a term (one that text can
%   hold), and call(Restore, Term), after the projector's initializeDB/0,
%   puts it back. Name tells the parts apart in a snapshot.

%!  refuses(-Reason) is semidet.
%
%   Hook. The run's state cannot be saved now; Reason (text) says why.

% 2: the bat projector's rolled values and executed actions are tries
% (state_term/3), no longer clauses of db_gval/3 and db_executed/2: a
% format-1 snapshot restored by this code would lose them, so it is refused.
snapshot_format(2).

%!  snapshot_text(+Program, +History, -Result) is det.
%
%   Result is ok(Text), Text the state of the run (Program, History and the
%   database) in canonical text, or refused(Reason) when it cannot be
%   saved (Reason: text for the log).
snapshot_text(Program, History, Result) :-
    (   refuses(Reason)
    ->  Result = refused(Reason)
    ;   snapshot_format(Format),
        predicates_state(Predicates0),
        terms_state(Terms),
        append(Predicates0, Terms, Predicates),
        flags_state(Flags),
        Snapshot = indigologd_snapshot(Format, Program, History, Predicates, Flags),
        writable(Snapshot, Result)
    ).

writable(Snapshot, refused('the state holds a cyclic term')) :-
    cyclic_term(Snapshot),
    !.
writable(Snapshot, refused('the state holds constrained variables (attributes are not saved)')) :-
    term_attvars(Snapshot, [_|_]),
    !.
writable(Snapshot, Result) :-
    format(string(Text), "~k", [Snapshot]),
    (   catch(term_string(Back, Text), _, fail),
        Back =@= Snapshot
    ->  Result = ok(Text)
    ;   Result = refused('the state holds a term that cannot be read back from text (a stream, a clause reference, a blob)')
    ).

predicates_state(Predicates) :-
    findall(PI, state_pi(PI), PIs0),
    sort(PIs0, PIs),
    maplist(predicate_state, PIs, Predicates).

state_pi(PI) :-
    state_predicate(PI).
state_pi(user:Name/Arity) :-
    predicate_property(user:Head, dynamic),
    \+ predicate_property(user:Head, imported_from(_)),
    \+ predicate_property(user:Head, multifile),
    \+ predicate_property(user:Head, thread_local),
    \+ predicate_property(user:Head, volatile),
    functor(Head, Name, Arity).

predicate_state(Module:Name/Arity, clauses(Module:Name/Arity, Clauses)) :-
    functor(Head, Name, Arity),
    (   current_predicate(Module:Name/Arity)
    ->  findall(Clause, clause_of(Module, Head, Clause), Clauses)
    ;   Clauses = []
    ).

clause_of(Module, Head, Clause) :-
    clause(Module:Head, Body),
    (   Body == true
    ->  Clause = Head
    ;   Clause = (Head :- Body)
    ).

% Each part of the state a state_term/3 hook names is saved as
% term(Name, Term) among the predicates' clauses (a snapshot without any
% is restored as before).
terms_state(Terms) :-
    findall(Name-Save, state_term(Name, Save, _), Pairs0),
    sort(Pairs0, Pairs),
    findall(term(Name, Term), ( member(Name-Save, Pairs), call(Save, Term) ), Terms).

flags_state(Flags) :-
    findall(Key, state_flag(Key), Keys0),
    sort(Keys0, Keys),
    findall(flag(Key, Value), ( member(Key, Keys), get_flag(Key, Value) ), Flags).

%!  restore_snapshot(+Text, -Program, -History) is det.
%
%   Restore the database from the snapshot Text (snapshot_text/3), after
%   the projector's initializeDB/0; Program and History are the run's.
%   Raises an exception when Text is no snapshot of this format.
restore_snapshot(Text, Program, History) :-
    term_string(Snapshot, Text),
    snapshot_format(Format),
    (   Snapshot = indigologd_snapshot(Format, Program, History, Predicates, Flags)
    ->  true
    ;   Snapshot = indigologd_snapshot(Other, _, _, _, _)
    ->  format(atom(Message), "the journal's snapshot is of format ~w; this indigologd reads format ~w (resume with the indigologd that wrote it, or start a new journal)", [Other, Format]),
        throw(error(format(Message), _))
    ;   throw(error(domain_error(indigologd_snapshot, Text), _))
    ),
    maplist(restore_predicate, Predicates),
    maplist(restore_flag, Flags).

restore_predicate(term(Name, Term)) :-
    !,
    (   state_term(Name, _, Restore)
    ->  call(Restore, Term)
    ;   throw(error(existence_error(state_term, Name), _))
    ).
restore_predicate(clauses(Module:Name/Arity, Clauses)) :-
    functor(Head, Name, Arity),
    (   current_predicate(Module:Name/Arity)
    ->  retractall(Module:Head)
    ;   dynamic(Module:Name/Arity)
    ),
    forall(member(Clause, Clauses), assertz(Module:Clause)).

restore_flag(flag(Key, Value)) :-
    set_flag(Key, Value).
