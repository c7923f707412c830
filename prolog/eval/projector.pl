:- module(projector,
          [ set_projector/1,          % +Name
            current_projector/1,      % -Name
            eval/3,                   % +Cond, +H, ?Bool
            initializeDB/0,
            finalizeDB/0,
            handle_sensing/4,         % +A, +H, +S, -H1
            sensing/2,                % +A, -Outcomes
            sensed/3,                 % +A, -S, +H
            domain/2,                 % ?V, +D
            getdomain/2,              % +D, -L
            calc_arg/3,               % +A, -A1, +H
            before/2,                 % +H1, +H2
            assume/4,                 % +F, +V, +H, -H1
            system_action/1,          % ?A
            must_roll/1,              % +H
            can_roll/1,               % +H
            roll_db/2,                % +H, -H1
            debug_snapshot/2,         % +H, -Pairs
            set_roll_policy/1,        % +Policy
            history_position/2        % +H, -Position
          ]).
/** <module> The projector interface

The cycle and the transition system ask the projector through this module
only. Each predicate calls the predicate of the same name in the selected
projector module (`bat` by default; `know` for possible-values domains),
which must export the same list. The projector module is loaded from this
directory when selected.

This module also counts the actions rolled forward, so that a position in
the whole run (history_position/2) can be compared across rolls.
*/

:- use_module(bat, []).

:- dynamic selected/1.

selected(bat).

%!  set_projector(+Name) is det.
%
%   Select the projector module Name (`bat`, `know`, ...), loading
%   `Name.pl` from this directory when needed.
set_projector(Name) :-
    must_be(atom, Name),
    load_projector(Name),
    retractall(selected(_)),
    assertz(selected(Name)).

load_projector(Name) :-
    current_module(Name),
    !.
load_projector(Name) :-
    module_property(projector, file(File)),
    file_directory_name(File, Dir),
    directory_file_path(Dir, Name, Path),
    use_module(Path, []).

%!  current_projector(-Name) is det.
%
%   Name is the selected projector module.
current_projector(Name) :-
    selected(Name).

%!  eval(+Cond, +H, ?Bool) is nondet.
%   Cond has truth value Bool at history H.
eval(C, H, B) :- selected(M), M:eval(C, H, B).

%!  initializeDB is det.
%   Reset the projector's database to the initial situation.
initializeDB :-
    set_flag(projector_rolled, 0),
    selected(M),
    M:initializeDB.

%!  finalizeDB is det.
%   Release the projector's database.
finalizeDB :- selected(M), M:finalizeDB.

%!  handle_sensing(+A, +H, +S, -H1) is det.
%   H1 is H (with A at its front) plus the outcome S of A.
handle_sensing(A, H, S, H1) :- selected(M), M:handle_sensing(A, H, S, H1).

%!  sensing(+A, -Outcomes) is semidet.
%   A is a sensing action with possible Outcomes.
sensing(A, Os) :- selected(M), M:sensing(A, Os).

%!  sensed(+A, -S, +H) is semidet.
%   A got outcome S, most recently, in H.
sensed(A, S, H) :- selected(M), M:sensed(A, S, H).

%!  domain(?V, +D) is nondet.
%   V is an element of domain D.
domain(V, D) :- selected(M), M:domain(V, D).

%!  getdomain(+D, -L) is det.
%   L lists the elements of domain D.
getdomain(D, L) :- selected(M), M:getdomain(D, L).

%!  calc_arg(+A, -A1, +H) is nondet.
%   A1 is A with its fluent arguments replaced by their values at H.
calc_arg(A, A1, H) :- selected(M), M:calc_arg(A, A1, H).

%!  before(+H1, +H2) is semidet.
%   History H1 precedes (is a suffix of) H2.
before(H1, H2) :- selected(M), M:before(H1, H2).

%!  assume(+F, +V, +H, -H1) is det.
%   H1 is H where F is assumed to have value V.
assume(F, V, H, H1) :- selected(M), M:assume(F, V, H, H1).

%!  system_action(?A) is nondet.
%   A is handled by the cycle, not by a device.
system_action(A) :- selected(M), M:system_action(A).

%!  must_roll(+H) is semidet.
%   The database must be rolled forward before the next step.
must_roll(H) :- selected(M), M:must_roll(H).

%!  can_roll(+H) is semidet.
%   Rolling forward is worth it when idle.
can_roll(H) :- selected(M), M:can_roll(H).

%!  roll_db(+H, -H1) is det.
%
%   Roll the database forward; H1 is what remains of H. Counts the
%   actions rolled past for history_position/2.
roll_db(H, H1) :-
    selected(M),
    M:roll_db(H, H1),
    length(H, N0),
    length(H1, N1),
    get_flag(projector_rolled, R0),
    R is R0 + N0 - N1,
    set_flag(projector_rolled, R).

%!  debug_snapshot(+H, -Pairs) is det.
%   Pairs are the `Fluent-Value` pairs at H.
debug_snapshot(H, Pairs) :- selected(M), M:debug_snapshot(H, Pairs).

%!  set_roll_policy(+Policy) is det.
%   Policy is `default`, `off` or `roll(L,M,N)`.
set_roll_policy(P) :- selected(M), M:set_roll_policy(P).

%!  history_position(+H, -Position) is det.
%
%   Position is the number of history entries, in the whole run, up to
%   and including the front of H: those rolled past plus H's length.
history_position(H, P) :-
    get_flag(projector_rolled, R),
    length(H, N),
    P is R + N.
