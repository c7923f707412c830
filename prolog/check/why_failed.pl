:- module(why_failed,
          [ explain_failure/3,        % +E, +H, -Text
            blocked/3                 % +E, +H, -Blocked
          ]).
/** <module> Why a run failed: the blocked element of the program and its cause

When the cycle finds that the program E, at history H, has no transition
and is not final, explain_failure/3 says why, in the terms the author
wrote: the first element of E that cannot step (the internal forms a
search or gexec leaves, such as follow/5, are taken off) and the cause:

  - an action that is not declared (no prim_action/1), or not for these
    arguments;
  - an action whose precondition is missing (no poss/2) or false now,
    with the condition and the values of the fluents it reads;
  - a test that is false, with the fluent values it read, or that names
    no fluent at all (a misspelt or undeclared fluent);
  - a term that is neither an action, a procedure nor a construct;
  - an interrupt loop that cannot end (its condition is false and no
    stop_interrupts ended the interrupts);
  - a search that found no complete execution.

Every question is asked of the projector and the transition system as
the cycle asked them, at the same history; nothing is executed.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(time)).
:- use_module(domain_names).
:- use_module(app_check, [condition_problem/3]).
:- use_module('../transfinal/transfinal', [trans/4, final/2]).
:- use_module('../eval/projector', [eval/3, calc_arg/3, getdomain/2]).

%!  explain_failure(+E, +H, -Text:string) is det.
%
%   Text says which element of E blocks at H and why: `blocked at
%   ELEMENT (in proc P): CAUSE`.
explain_failure(E, H, Text) :-
    catch(blocked(E, H, Blocked), Error, Blocked = error(Error)),
    !,
    blocked_text(Blocked, Text).
explain_failure(E, _, Text) :-
    strip_wrappers(E, E1),
    format(string(Text), "~q cannot step and is not final", [E1]).

blocked_text(error(Error), Text) :-
    !,
    message_to_codes_safe(Error, Msg),
    format(string(Text), "no explanation (~w)", [Msg]).
blocked_text(blocked(Element, Procs, Cause), Text) :-
    strip_wrappers(Element, Shown),
    (   Procs == []
    ->  Ctx = ""
    ;   reverse(Procs, InOrder),
        maplist([P, S]>>format(string(S), "~q", [P]), InOrder, Ss),
        atomic_list_concat(Ss, ' > ', Chain),
        format(string(Ctx), " (in proc ~w)", [Chain])
    ),
    format(string(Text), "blocked at ~q~w: ~w", [Shown, Ctx, Cause]).

message_to_codes_safe(Error, Msg) :-
    catch(message_to_codes(Error, _, Codes), _, fail),
    !,
    string_codes(Msg, Codes).
message_to_codes_safe(Error, Msg) :-
    format(string(Msg), "~q", [Error]).

message_to_codes(Error, _, Codes) :-
    '$messages':translate_message(Error, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

%!  blocked(+E, +H, -Blocked) is semidet.
%
%   Blocked is blocked(Element, Procs, Cause): Element is the first part
%   of E that cannot step at H, Procs the procedures it was reached
%   through (innermost first), Cause the text of why.
blocked(E, H, Blocked) :-
    blocked(E, H, [], Blocked).

blocked(E, _, Ps, blocked(E, Ps, "the program is an unbound variable")) :-
    var(E),
    !.
blocked(follow(E, _, _, _, _), H, Ps, B) :-
    !,
    blocked_search(search(E), E, H, Ps, B).
blocked(search(E), H, Ps, B) :-
    !,
    blocked_search(search(E), E, H, Ps, B).
blocked(search(E, M), H, Ps, B) :-
    !,
    blocked_search(search(E, M), E, H, Ps, B).
blocked(searchn(E, O), H, Ps, B) :-
    !,
    blocked_search(searchn(E, O), E, H, Ps, B).
blocked([E|L], H, Ps, B) :-
    !,
    (   L \== [],
        quietly_final(E, H)
    ->  blocked(L, H, Ps, B)
    ;   blocked(E, H, Ps, B)
    ).
blocked(?(C), H, Ps, blocked(?(C), Ps, Cause)) :-
    !,
    test_cause(C, H, Cause).
blocked(??(C), H, Ps, blocked(??(C), Ps, Cause)) :-
    !,
    test_cause(C, H, Cause).
blocked(if(C, E1), H, Ps, B) :-
    !,
    blocked(if(C, E1, []), H, Ps, B).
blocked(if(C, E1, E2), H, Ps, B) :-
    !,
    (   holds(C, H)
    ->  blocked(E1, H, Ps, B)
    ;   blocked(E2, H, Ps, B)
    ).
blocked(while(interrupts_running, if(C, E, ?(false))), H, Ps, B) :-
    !,
    blocked_interrupt(interrupt(C, E), C, E, H, Ps, B).
blocked(interrupt(C, E), H, Ps, B) :-
    !,
    blocked_interrupt(interrupt(C, E), C, E, H, Ps, B).
blocked(interrupt(V, C, E), H, Ps, B) :-
    !,
    blocked_interrupt(interrupt(V, C, E), some(V, C), E, H, Ps, B).
% A while that is not final has a true condition: its body blocks.
blocked(while(_, E), H, Ps, B) :-
    !,
    blocked(E, H, Ps, B).
blocked(executed_interrupts(Is, _, E2), H, Ps, B) :-
    !,
    transfinal:interrupt_chain(Is, E2, Chain),
    blocked(Chain, H, Ps, B).
blocked(prioritized_interrupts(L), H, Ps, B) :-
    !,
    (   L = [I|_]
    ->  blocked(I, H, Ps, B)
    ;   B = blocked(prioritized_interrupts(L), Ps, "no interrupt can fire")
    ).
blocked(E, H, Ps, B) :-
    two_branches(E, E1, E2),
    !,
    (   quietly_final(E1, H)
    ->  blocked(E2, H, Ps, B)
    ;   quietly_final(E2, H)
    ->  blocked(E1, H, Ps, B)
    ;   blocked(E1, H, Ps, B)
    ).
blocked(E, H, Ps, B) :-
    one_body(E, Body),
    !,
    blocked(Body, H, Ps, B).
blocked(gexec_run(C, E), H, Ps, B) :-
    !,
    (   holds(C, H)
    ->  blocked(E, H, Ps, B)
    ;   condition_values(C, H, Values),
        format(string(Cause), "the guard ~q of gexec is false now~w", [C, Values]),
        B = blocked(gexec(C, E), Ps, Cause)
    ).
blocked(pi(V, D, E), H, Ps, B) :-
    !,
    blocked_pi(pi(V, D, E), V, D, E, H, Ps, B).
blocked(E, _, Ps, blocked(E, Ps, Cause)) :-
    construct_term(E),
    !,
    format(string(Cause), "no step of this ~q construct is possible now", [E]).
blocked(E, H, Ps, B) :-
    procedure_term(E),
    !,
    user:proc(E, Body),
    !,
    blocked(Body, H, [E|Ps], B).
blocked(A, H, Ps, blocked(A, Ps, Cause)) :-
    action_cause(A, H, Cause).

two_branches(ndet(E1, E2), E1, E2).
two_branches(wndet(E1, E2), E1, E2).
two_branches(rndet(E1, E2), E1, E2).
two_branches(conc(E1, E2), E1, E2).
two_branches(pconc(E1, E2), E1, E2).
two_branches(rconc(E1, E2), E1, E2).

one_body(star(E), E).
one_body(star(E, _), E).
one_body(iconc(E), E).
one_body(atomic(E), E).
one_body(time(E, _), E).
one_body(ttime(E, _), E).
one_body(gexec(_, E), E).

% A search that finds no complete execution: the reason is E's own first
% blocked element when E cannot step at all, else that every way E can
% go ends blocked.
blocked_search(Search, E, H, Ps, B) :-
    (   \+ quietly_steps(E, H)
    ->  blocked(E, H, Ps, B)
    ;   strip_wrappers(Search, Shown),
        B = blocked(Shown, Ps,
                    "the search found no complete execution: every way the program can go ends \c
                     blocked or not final")
    ).

blocked_interrupt(I, C, E, H, Ps, B) :-
    (   holds(C, H)
    ->  blocked(E, H, Ps, B)
    ;   condition_values(C, H, Values),
        format(string(Cause),
               "the interrupt loop is not final: its condition ~q is false now~w; \c
                nothing ends the loop (no stop_interrupts: interrupts_running holds; \c
                prioritized_interrupts/1 adds one)", [C, Values]),
        B = blocked(I, Ps, Cause)
    ).

blocked_pi(Pi, V, D, E, H, Ps, B) :-
    (   catch(getdomain(D, [X|_]), _, fail),
        subv(V, X, E, E1)
    ->  blocked(E1, H, Ps, blocked(Elem, Ps1, Cause0)),
        format(string(Cause), "~w (for ~q = ~q, the first of ~q; no value lets it step)",
               [Cause0, V, X, D]),
        B = blocked(Elem, Ps1, Cause)
    ;   B = blocked(Pi, Ps, "no value of the domain lets the body step")
    ).

                 /*******************************
                 *           ACTIONS            *
                 *******************************/

action_cause(A, H, Cause) :-
    (   catch(calc_arg(A, A1, H), _, fail)
    ->  true
    ;   A1 = A
    ),
    action_cause1(A, A1, H, Cause).

action_cause1(A, _, _, Cause) :-
    \+ callable(A),
    !,
    format(string(Cause), "~q is not a program", [A]).
action_cause1(_, A1, H, Cause) :-
    catch(user:prim_action(A1), _, fail),
    !,
    poss_cause(A1, H, Cause).
action_cause1(A, _, _, Cause) :-
    exogenous_action(A),
    \+ declared_action(A),
    !,
    format(string(Cause),
           "~q is an exogenous action but no primitive action (prim_action/1): \c
            a program cannot execute it", [A]).
action_cause1(A, A1, _, Cause) :-
    declared_action(A),
    !,
    functor(A, N, Ar),
    format(string(Cause), "~q is not an action: prim_action/1 declares ~q, but not ~q",
           [A1, N/Ar, A1]).
action_cause1(A, A1, _, Cause) :-
    has_poss_clause(A1),
    !,
    functor(A, N, Ar),
    format(string(Cause),
           "~q is not declared as an action: no prim_action/1 clause for ~q (poss/2 has one)",
           [A, N/Ar]).
action_cause1(A, _, _, Cause) :-
    functor(A, N, Ar),
    known_program_names(Known),
    similar_names(N/Ar, Known, Similar),
    (   Similar == []
    ->  Hint = ""
    ;   maplist([P, S]>>format(string(S), "~q", [P]), Similar, Ss),
        atomic_list_concat(Ss, ' or ', Alts),
        format(string(Hint), "; did you mean ~w?", [Alts])
    ),
    format(string(Cause),
           "~q is neither an action (prim_action/1), a procedure (proc/2) nor a construct~w",
           [A, Hint]).

has_poss_clause(A) :-
    current_predicate(user:poss/2),
    catch(once(user:poss(A, _)), _, fail).

poss_cause(A, H, Cause) :-
    findall(C, catch(user:poss(A, C), _, fail), Cs),
    (   Cs == []
    ->  (   user_defined(pos/2)
        ->  Hint = " (pos/2 is defined: did you mean poss/2?)"
        ;   Hint = ""
        ),
        functor(A, N, Ar),
        format(string(Cause), "~q has no precondition: no poss/2 clause for ~q~w",
               [A, N/Ar, Hint])
    ;   Cs = [C|_],
        condition_values(C, H, Values),
        (   app_check:condition_problem(C, [], Problem)
        ->  format(string(Extra), "; ~w", [Problem])
        ;   Extra = ""
        ),
        format(string(Cause), "the precondition of ~q is false now: poss(~q, ~q)~w~w",
               [A, A, C, Values, Extra])
    ).

                 /*******************************
                 *            TESTS             *
                 *******************************/

test_cause(C, H, Cause) :-
    (   condition_problem(C, [], Problem)
    ->  format(string(Cause), "the test cannot hold: ~w", [Problem])
    ;   condition_values(C, H, Values),
        format(string(Cause), "the test ~q is false now~w", [C, Values])
    ).

%   condition_values(+C, +H, -Text): ", where F = V, ..." for the ground
%   fluents C reads, or "".
condition_values(C, H, Text) :-
    findall(F, fluent_in(C, F), Fs0),
    list_to_set(Fs0, Fs),
    findall(S, ( member(F, Fs), fluent_value_text(F, H, S) ), Ss),
    (   Ss == []
    ->  Text = ""
    ;   atomic_list_concat(Ss, ', ', All),
        format(string(Text), ", where ~w", [All])
    ).

fluent_in(T, _) :-
    var(T),
    !,
    fail.
fluent_in(T, T) :-
    ground(T),
    fluent_term(T).
fluent_in(T, F) :-
    compound(T),
    T =.. [_|Args],
    member(A, Args),
    fluent_in(A, F).

fluent_value_text(F, H, Text) :-
    (   rel_fluent_term(F)
    ->  (   catch(eval(F, H, B), _, fail)
        ->  true
        ;   B = unknown
        )
    ;   (   catch(eval(V0 = F, H, true), _, fail)
        ->  B = V0
        ;   B = unknown
        )
    ),
    format(string(Text), "~q = ~q", [F, B]).

                 /*******************************
                 *        QUIET QUESTIONS       *
                 *******************************/

% The questions asked while explaining must not raise or run for long.
quietly_final(E, H) :-
    catch(call_with_time_limit(2, final(E, H)), _, fail).

quietly_steps(E, H) :-
    catch(call_with_time_limit(2, once(trans(E, H, _, _))), _, fail).

holds(C, H) :-
    catch(call_with_time_limit(2, once(eval(C, H, true))), _, fail).

subv(V, X, E, E1) :-
    transfinal:subv(V, X, E, E1).
