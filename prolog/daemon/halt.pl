:- module(daemon_halt, []).
/** <module> halt/0 and halt/1 called by the application end the run cleanly

An application's code (a poss/2 condition, a procedure's test, a legacy
file's helper) may call halt/0 or halt/1. Prolog's own halt would end the
daemon's process there and then: no `end` record in the trace, devices left
running, exit status 0 whatever happened. In the daemon, halt is a request
to end the run instead:

  - halt/0 and halt/1 called from module `user` (where applications are
    loaded) are redefined here: they tell the daemon (daemon_halt/1, a
    foreign predicate of the executable), which ends the run as `halted`
    through its normal end (devices terminated, `end` record), and then
    unwind the goal with the exception indigologd_halt(Status).
  - halt called from any other module (an application written as a
    module, say) reaches Prolog's halt; the at_halt/1 hook below cancels
    it while a run is going on, and the daemon ends the run the same way
    (halt then fails where it was called).
  - Before the run (while the files load), halt/0 in a directive is a load
    error: the exception's message says the application called halt.
  - Outside the daemon (plain swipl loading these files, the test suites),
    daemon_halt/1 does not exist and halt is Prolog's own.
*/

:- redefine_system_predicate(user:halt).
:- redefine_system_predicate(user:halt(_)).

user:halt :-
    daemon_halt:request_halt(0).
user:halt(Status) :-
    daemon_halt:request_halt(Status).

%!  request_halt(+Status) is det.
%
%   Asks the daemon to end the run (exit status: see the README's exit
%   codes), then throws indigologd_halt(Status) so that the goal that
%   called halt goes no further. Prolog's halt(Status) outside the daemon.
request_halt(Status) :-
    (   in_daemon
    ->  ignore(catch(indigologd:daemon_halt(Status), _, fail)),
        throw(indigologd_halt(Status))
    ;   system:halt(Status)
    ).

in_daemon :-
    current_predicate(indigologd:daemon_halt/1).

:- at_halt(daemon_halt:on_halt).

% Prolog's halt reached while a run is going on: the daemon ends the run
% itself. daemon_halt/1 fails when no run is going on (while loading, at
% the daemon's own exit): the halt goes ahead.
% Asking the daemon to stop interrupts the step: that exception, taken here
% (in a hook it would only be printed), comes once the halt is cancelled.
on_halt :-
    in_daemon,
    catch(( indigologd:daemon_halt(unknown),
            cancel_halt('the daemon ends the run')
          ),
          indigologd_interrupt(_),
          cancel_halt('the daemon ends the run')),
    !.
on_halt.

:- multifile prolog:message//1.
prolog:message(indigologd_halt(Status)) -->
    [ 'the application called halt(~q)'-[Status] ].
