:- module(projector,
          [ set_projector/1,          % +Name
            current_projector/1,      % -Name
            eval/3,                   % +Cond, +H, ?Bool
            possibly/2,               % +Cond, +H
            initializeDB/0,
            finalizeDB/0,
            handle_sensing/4,         % +A, +H, +S, -H1
            sensing/2,                % +A, -Outcomes
            may_sense/0,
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
            forget_executed/1,        % +A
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

% The count of actions rolled past (history_position/2) is part of a run's
% state, for the journal's snapshots (prolog/daemon/run_snapshot.pl).
:- multifile run_snapshot:state_flag/1.
run_snapshot:state_flag(projector_rolled).

%!  set_projector(+Name) is det.
%
%   Select the projector module Name (`bat`, `know`, ...), loading
%   `Name.pl` from this directory when needed.
set_projector(Name) :-
    must_be(atom, Name),
    load_projector(Name),
    retractall(selected(_)),
    assertz(selected(Name)),
    forward_to(Name).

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

%!  initializeDB is det.
%   Reset the projector's database to the initial situation.
initializeDB :-
    set_flag(projector_rolled, 0),
    selected(M),
    M:initializeDB.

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

                 /*******************************
                 *     FORWARDED PREDICATES     *
                 *******************************/

% Each of these calls the predicate of the same name in the selected
% projector module; the clauses are made when the projector is selected
% (forward_to/1), so a call costs no lookup of the selection.

%!  eval(+Cond, +H, ?Bool) is nondet.
%   Cond has truth value Bool at history H.
%!  possibly(+Cond, +H) is nondet.
%   Cond holds at H in some state the projector takes as possible (for
%   `bat`: Cond is true; for `know`: Cond is possibly true).
%!  finalizeDB is det.
%   Release the projector's database.
%!  handle_sensing(+A, +H, +S, -H1) is det.
%   H1 is H (with A at its front) plus the outcome S of A.
%!  sensing(+A, -Outcomes) is semidet.
%   A is a sensing action with possible Outcomes.
%!  may_sense is semidet.
%   Some action may be a sensing action (the domain declares sensing at
%   all); when not, sensing/2 fails for every action.
%!  sensed(+A, -S, +H) is semidet.
%   A got outcome S, most recently, in H.
%!  domain(?V, +D) is nondet.
%   V is an element of domain D.
%!  getdomain(+D, -L) is det.
%   L lists the elements of domain D.
%!  calc_arg(+A, -A1, +H) is nondet.
%   A1 is A with its fluent arguments replaced by their values at H.
%!  before(+H1, +H2) is semidet.
%   History H1 precedes (is a suffix of) H2.
%!  assume(+F, +V, +H, -H1) is det.
%   H1 is H where F is assumed to have value V.
%!  system_action(?A) is nondet.
%   A is handled by the cycle, not by a device.
%!  must_roll(+H) is semidet.
%   The database must be rolled forward before the next step.
%!  can_roll(+H) is semidet.
%   Rolling forward is worth it when idle.
%!  debug_snapshot(+H, -Pairs) is det.
%   Pairs are the `Fluent-Value` pairs at H.
%!  set_roll_policy(+Policy) is det.
%   Policy is `default`, `off` or `roll(L,M,N)`.
%!  forget_executed(+A) is det.
%   The rolled database no longer remembers that A was executed.

forwarded([ eval/3, possibly/2, finalizeDB/0, handle_sensing/4, sensing/2, may_sense/0, sensed/3,
            domain/2, getdomain/2, calc_arg/3, before/2, assume/4,
            system_action/1, must_roll/1, can_roll/1, debug_snapshot/2,
            set_roll_policy/1, forget_executed/1 ]).

:- forwarded(PIs), dynamic(PIs).

forward_to(Module) :-
    forwarded(PIs),
    forall(member(Name/Arity, PIs),
           ( functor(Head, Name, Arity),
             retractall(Head),
             assertz((Head :- Module:Head)) )).

:- forward_to(bat).

%!  history_position(+H, -Position) is det.
%
%   Position is the number of history entries, in the whole run, up to
%   and including the front of H: those rolled past plus H's length.
history_position(H, P) :-
    get_flag(projector_rolled, R),
    length(H, N),
    P is R + N.
