:- module(cycle_sim, [ run_online/4 ]).
/** <module> The cycle of docs/language.md, in Prolog, for tests

A stand-in for the C++ cycle: roll when must_roll/1 says so, put the
scripted exogenous actions due at this step at the front of the history,
final before trans, commit to the first step, handle the system actions
and sensing outcomes the way the cycle does.
*/

:- use_module('../../../prolog/transfinal/transfinal').
:- use_module('../../../prolog/eval/projector').

%!  run_online(+E, +Options, -Actions, -Result) is det.
%
%   Run E online from the empty history (reset_exec restarts `main`). Actions lists, oldest first,
%   everything the cycle saw: executed actions, exogenous actions
%   (`exog(A)`), sensing outcomes (`e(A,S)`), system actions. Result is
%   `final`, `failed` or `limit`. Options: exog(Pairs) with `StepNo-A`
%   (A arrives before step StepNo, counting from 0), sense(Goal) called
%   as Goal(A, S) for sensing outcomes, max(N) steps (default 500).
run_online(E, Options, Actions, Result) :-
    initializeDB,
    option_or(exog(Exog), Options, []),
    option_or(sense(Sense), Options, no_sensing),
    option_or(max(Max), Options, 500),
    loop(E, [], 0, Max, Exog, Sense, Actions, Result).

option_or(Opt, Options, Default) :-
    (   memberchk(Opt, Options)
    ->  true
    ;   arg(1, Opt, Default)
    ).

loop(_, _, N, Max, _, _, [], limit) :-
    N >= Max,
    !.
loop(E, H0, N, Max, Exog, Sense, Out, Result) :-
    (   must_roll(H0) -> roll_db(H0, H1) ; H1 = H0 ),
    findall(A, member(N-A, Exog), Arrived),
    add_exog(Arrived, H1, H, Out, Out1),
    N1 is N + 1,
    (   final(E, H)
    ->  Out1 = [], Result = final
    ;   trans(E, H, E1, H2)
    ->  after_step(E1, H, H2, N1, Max, Exog, Sense, Out1, Result)
    ;   Out1 = [], Result = failed
    ).

add_exog([], H, H, Out, Out).
add_exog([A|As], H0, H, [exog(A)|Out0], Out) :-
    add_exog(As, [A|H0], H, Out0, Out).

after_step(E, H, H, N, Max, Exog, Sense, Out, R) :-
    !,
    loop(E, H, N, Max, Exog, Sense, Out, R).
after_step(E, H, [A|H], N, Max, Exog, Sense, [A|Out], R) :-
    system_action(A),
    !,
    system_step(A, E, H, E1, H1),
    (   A == halt_exec -> Out = [], R = final
    ;   A == abort_exec -> Out = [], R = failed
    ;   loop(E1, H1, N, Max, Exog, Sense, Out, R)
    ).
after_step(E, _, [A|H], N, Max, Exog, Sense, [A|Out], R) :-
    (   sensing(A, _)
    ->  call(Sense, A, S),
        handle_sensing(A, [A|H], S, H1),
        Out = [e(A, S)|Out1]
    ;   H1 = [A|H],
        Out = Out1
    ),
    loop(E, H1, N, Max, Exog, Sense, Out1, R).

system_step(sim(_), E, H, E, H) :- !.
system_step(wait, E, H, E, H) :- !.
system_step(debug_exec, E, H, E, H1) :- !, delete(H, debug, H1).
system_step(break_exec, E, H, E, H1) :- !, delete(H, pause, H1).
system_step(reset_exec, _, _, main, []) :- !, initializeDB.
system_step(A, E, H, E, [A|H]).

no_sensing(A, _) :-
    throw(error(existence_error(sensing_outcome, A), _)).
