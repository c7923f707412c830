/*  Extensions: time, ttime, sim, wait, abort, and the system actions as
    programs. Included by transfinal.pl (module transfinal).
*/

construct(time(_, _)).
construct(ttime(_, _)).
construct(sim(_)).
construct(wait).
construct(abort).
construct(abort(_)).
construct(stop_interrupts).
construct(halt_exec).
construct(abort_exec).
construct(break_exec).
construct(pause_exec).
construct(reset_exec).
construct(debug_exec).
construct(start_exec).

% time(E,S): E's first step, if found within S seconds.
trans_c(time(E, S), H, E1, H1) :-
    within(S, trans(E, H, E1, H1)).
final_c(time(E, _), H) :-
    final(E, H).

% ttime(E,S): every step of E within S seconds.
trans_c(ttime(E, S), H, ttime(E1, S), H1) :-
    within(S, trans(E, H, E1, H1)).
final_c(ttime(E, _), H) :-
    final(E, H).

within(S, Goal) :-
    must_be(number, S),
    catch(call_with_time_limit(S, Goal), time_limit_exceeded, fail).

% sim(A): recorded, never executed; the projector applies A's effects.
trans_c(sim(A), H, [], [sim(A1)|H]) :-
    calc_arg(A, A1, H).

trans_c(wait, H, [], [wait|H]).

trans_c(abort, H, [], [abort_exec|H]).

% abort(C): from now on C is assumed false.
trans_c(abort(C), H, [], H1) :-
    assume(C, false, H, H1).

% The system actions as programs: one step, handled by the cycle.
trans_c(stop_interrupts, H, [], [stop_interrupts|H]).
trans_c(halt_exec, H, [], [halt_exec|H]).
trans_c(abort_exec, H, [], [abort_exec|H]).
trans_c(break_exec, H, [], [break_exec|H]).
trans_c(pause_exec, H, [], [pause_exec|H]).
trans_c(reset_exec, H, [], [reset_exec|H]).
trans_c(debug_exec, H, [], [debug_exec|H]).
trans_c(start_exec, H, [], [start_exec|H]).

construct(gexec2(_, _)).
construct(exogint(_, _)).

% gexec2(C,E): the 2002-2015 name of gexec's running form: E steps while
% C holds and ends as soon as C is known false.
trans_c(gexec2(C, E), H, gexec2(C, E1), H1) :-
    holds(C, H),
    trans(E, H, E1, H1).
final_c(gexec2(C, E), H) :-
    (   holds(neg(C), H)
    ->  true
    ;   final(E, H)
    ).

% exogint(E,C): E, whose step computation an exogenous action may cut
% short. The cycle already leaves a step the moment an exogenous event
% arrives and starts it again with the event in the history, so C (when
% to let the event interrupt) needs no test of its own here.
trans_c(exogint(E, C), H, exogint(E1, C), H1) :-
    trans(E, H, E1, H1).
final_c(exogint(E, _), H) :-
    final(E, H).
