:- module(app_check,
          [ check_application/1,      % -Findings
            finding_lines/2,          % +Findings, -Lines
            controllers/2,            % -Controllers, -Open
            controller_offered/1,     % +Text
            condition_problem/3,      % +C, +Bound, -Text
            where_text/2              % +Where, -Text
          ]).
/** <module> indigologd --check: what is wrong with an application, without running it

After the application is loaded (as for a run), check_application/1
lists what would make a run fail or misbehave:

  - a name used as a program (in a proc/2 body, an interrupt, a
    construct) that is neither an action, a procedure nor a construct;
  - a name used in a test or condition that is no fluent, procedure or
    predicate, or a comparison that reads no fluent;
  - an action without a poss/2 precondition;
  - a fluent without an initial value (initially/2);
  - an exogenous action that a program executes but that is no
    primitive action (the transition system executes only those);
  - a predicate whose name is one letter away from one the daemon reads
    (`pos/2` for `poss/2`).

Each finding has the file:line of the clause it comes from when Prolog
knows it. controllers/2 lists the controllers the application offers.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(domain_names).

%!  check_application(-Findings:list) is det.
%
%   Findings are finding(Where, Text) terms, Where is File:Line or
%   `none`, in file order where known.
check_application(Findings) :-
    findall(F, finding(F), Fs0),
    predsort(by_place, Fs0, Findings).

by_place(Order, finding(W1, T1), finding(W2, T2)) :-
    place_key(W1, K1),
    place_key(W2, K2),
    compare(Order0, K1-T1, K2-T2),
    ( Order0 == (=) -> Order = (<) ; Order = Order0 ).

place_key(File:Line, k(File, Line)) :- !.
place_key(_, k('~', 0)).

finding(F) :- program_finding(F).
finding(F) :- poss_finding(F).
finding(F) :- initially_finding(F).
finding(F) :- near_miss_finding(F).

%!  finding_lines(+Findings, -Lines:list(string)) is det.
%
%   Lines are the findings as `file:line: text` (or just text).
finding_lines(Findings, Lines) :-
    maplist(finding_line, Findings, Lines).

finding_line(finding(Where, Text), Line) :-
    (   where_text(Where, W)
    ->  format(string(Line), "~w: ~w", [W, Text])
    ;   format(string(Line), "~w", [Text])
    ).

%!  where_text(+Where, -Text) is semidet.
%
%   Text is File:Line with File relative to the working directory when
%   it is below it.
where_text(File:Line, Text) :-
    working_directory(Dir, Dir),
    (   atom_concat(Dir, Rel, File)
    ->  true
    ;   Rel = File
    ),
    format(string(Text), "~w:~w", [Rel, Line]).

                 /*******************************
                 *     PROGRAMS AND TESTS       *
                 *******************************/

program_finding(finding(Where, Text)) :-
    current_predicate(user:proc/2),
    clause(user:proc(Head, Body), _, Ref),
    ( clause_location(Ref, Where) -> true ; Where = none ),
    nonvar(Head),
    (   condition_body(Body)
    ->  condition_problem(Body, [], Problem)
    ;   program_problem(Body, [], Problem)
    ),
    functor(Head, N, A),
    format(string(Text), "in proc ~q: ~w", [N/A, Problem]).

% A proc/2 whose body is no program but a condition is an abbreviation
% for the condition (DOMAINS.md): its body is checked as one.
condition_body(Body) :-
    nonvar(Body),
    program_term_kind(Body, unknown),
    (   connective(Body, _, [], _)
    ;   fluent_term(Body)
    ;   comparison(Body)
    ;   defined_goal(Body)
    ),
    !.

% program_problem(+E, +Bound, -Text) is nondet: E, used as a program,
% has a problem described by Text. Bound are the names pi/for/interrupt
% bind (they are variables of the program, not names of the domain).
program_problem(E, _, _) :-
    var(E),
    !,
    fail.
program_problem(E, Bound, Text) :-
    program_term_kind(E, Kind),
    program_problem(Kind, E, Bound, Text).

program_problem(construct, E, Bound, Text) :-
    construct_roles(E, Roles),
    E =.. [_|Args],
    bind_names(E, Bound, Bound1),
    nth1(I, Roles, Role),
    nth1(I, Args, Arg),
    role_problem(Role, Arg, Bound1, Text).
program_problem(action, E, _, Text) :-
    exogenous_action(E),
    \+ declared_action(E),
    \+ builtin_action(E),
    format(string(Text),
           "~q is an exogenous action but no primitive action (prim_action/1): \c
            a program cannot execute it", [E]).
program_problem(unknown, E, Bound, Text) :-
    \+ bound_name(E, Bound),
    unknown_program_text(E, Text).

role_problem(p, Arg, Bound, Text) :-
    program_problem(Arg, Bound, Text).
role_problem(ps, Arg, Bound, Text) :-
    is_list(Arg),
    member(E, Arg),
    program_problem(E, Bound, Text).
role_problem(c, Arg, Bound, Text) :-
    condition_problem(Arg, Bound, Text).

unknown_program_text(E, Text) :-
    callable(E),
    has_poss(E),
    !,
    functor(E, N, A),
    format(string(Text),
           "~q is not declared as an action: no prim_action/1 clause for ~q (poss/2 has one)",
           [E, N/A]).
unknown_program_text(E, Text) :-
    functor(E, N, A),
    known_program_names(Known),
    similar_names(N/A, Known, Similar),
    suggestion(Similar, Hint),
    (   \+ atom(E), \+ compound(E)
    ->  format(string(Text), "~q is not a program", [E])
    ;   format(string(Text),
               "~q is neither an action (prim_action/1), a procedure (proc/2) nor a construct~w",
               [E, Hint])
    ).

suggestion([], "") :- !.
suggestion(Similar, Hint) :-
    atomic_list_concat_pi(Similar, Text),
    format(string(Hint), "; did you mean ~w?", [Text]).

atomic_list_concat_pi(PIs, Text) :-
    maplist([N/A, S]>>format(string(S), "~q", [N/A]), PIs, Ss),
    atomic_list_concat(Ss, ' or ', Text).

% construct_roles(+E, -Roles): what each argument of construct E is: p a
% program, ps a list of programs, c a condition, x anything else. A
% construct the table does not know has its arguments left alone.
construct_roles(E, Roles) :-
    functor(E, N, A),
    (   role_table(N, A, Roles0)
    ->  Roles = Roles0
    ;   length(Roles, A),
        maplist(=(x), Roles)
    ).

role_table('[|]', 2, [p, p]).
role_table(?, 1, [c]).
role_table(??, 1, [c]).
role_table(ndet, 2, [p, p]).
role_table(wndet, 2, [p, p]).
role_table(rndet, 2, [p, p]).
role_table(if, 3, [c, p, p]).
role_table(if, 2, [c, p]).
role_table(while, 2, [c, p]).
role_table(star, 1, [p]).
role_table(star, 2, [p, x]).
role_table(pi, 2, [x, p]).
role_table(pi, 3, [x, x, p]).
role_table(rpi, 2, [x, p]).
role_table(rpi, 3, [x, x, p]).
role_table(for, 3, [x, x, p]).
role_table(conc, 2, [p, p]).
role_table(pconc, 2, [p, p]).
role_table(rconc, 2, [p, p]).
role_table(iconc, 1, [p]).
role_table(rconc, 1, [ps]).
role_table(rrobin, 1, [ps]).
role_table(interrupt, 2, [c, p]).
role_table(interrupt, 3, [x, c, p]).
role_table(prioritized_interrupts, 1, [ps]).
role_table(gexec, 2, [c, p]).
role_table(goal, 4, [c, p, c, p]).
role_table(atomic, 1, [p]).
role_table(sync, 1, [ps]).
role_table(search, 1, [p]).
role_table(search, 2, [p, x]).
role_table(searchn, 2, [p, x]).
role_table(searchc, 1, [p]).
role_table(searchc, 2, [p, x]).
role_table(time, 2, [p, x]).
role_table(ttime, 2, [p, x]).
role_table(abort, 1, [c]).

% The names a construct binds for its arguments.
bind_names(pi(V, _), B, B1) :- !, add_names(V, B, B1).
bind_names(pi(V, _, _), B, B1) :- !, add_names(V, B, B1).
bind_names(rpi(V, _), B, B1) :- !, add_names(V, B, B1).
bind_names(rpi(V, _, _), B, B1) :- !, add_names(V, B, B1).
bind_names(for(V, _, _), B, B1) :- !, add_names(V, B, B1).
bind_names(interrupt(V, _, _), B, B1) :- !, add_names(V, B, B1).
bind_names(_, B, B).

add_names(V, B, B) :- var(V), !.
add_names([], B, B) :- !.
add_names([V|Vs], B, B1) :- !, add_names(V, B, B2), add_names(Vs, B2, B1).
add_names((V, _), B, B1) :- !, add_names(V, B, B1).
add_names(V, B, [V|B]) :- atomic(V), !.
add_names(_, B, B).

bound_name(E, Bound) :-
    atomic(E),
    memberchk(E, Bound).

%!  condition_problem(+C, +Bound, -Text) is nondet.
%
%   Condition C uses a name that is no fluent, procedure or predicate, or
%   is a comparison that reads no fluent. Bound: names bound by the
%   program (pi, for) around C.
condition_problem(C, _, _) :-
    var(C),
    !,
    fail.
condition_problem(C, Bound, Text) :-
    connective(C, Parts, Bound, Bound1),
    !,
    member(P, Parts),
    condition_problem(P, Bound1, Text).
condition_problem(C, _, _) :-
    ( fluent_term(C) ; procedure_term(C) ),
    !,
    fail.
condition_problem(C, Bound, Text) :-
    callable(C),
    \+ bound_name(C, Bound),
    \+ defined_goal(C),
    !,
    functor(C, N, A),
    known_fluent_names(Fluents),
    similar_names(N/A, Fluents, Similar),
    suggestion(Similar, Hint),
    format(string(Text),
           "test ~q: ~q is no fluent (prim_fluent/1, fun_fluent/1, rel_fluent/1), procedure or predicate~w",
           [C, N/A, Hint]).
condition_problem(C, Bound, Text) :-
    compound(C),
    comparison(C),
    ground(C),
    C =.. [_|Args],
    \+ ( member(A, Args), reads_fluent(A, Bound) ),
    \+ ( member(A, Args), sub_term(S, A), atomic(S), bound_name(S, Bound) ),
    include(looks_like_fluent(Bound), Args, Suspects),
    Suspects \== [],
    known_fluent_names(Fluents),
    findall(S, ( member(T, Suspects), functor(T, N, Ar),
                 similar_names(N/Ar, Fluents, S0), member(S, S0) ), Similar0),
    list_to_set(Similar0, Similar),
    suggestion(Similar, Hint),
    atomic_list_concat_q(Suspects, SuspectText),
    is_are(Suspects, Verb),
    format(string(Text), "test ~q reads no fluent: ~w ~w not declared as a fluent~w",
           [C, SuspectText, Verb, Hint]).

is_are([_], is) :- !.
is_are(_, are).


atomic_list_concat_q(Ts, Text) :-
    maplist([T, S]>>format(string(S), "~q", [T]), Ts, Ss),
    atomic_list_concat(Ss, ', ', Text).

connective(and(A, B), [A, B], Bd, Bd).
connective((A, B), [A, B], Bd, Bd).
connective(or(A, B), [A, B], Bd, Bd).
connective((A ; B), [A, B], Bd, Bd).
connective(neg(A), [A], Bd, Bd).
connective(\+ A, [A], Bd, Bd).
connective(impl(A, B), [A, B], Bd, Bd).
connective(equiv(A, B), [A, B], Bd, Bd).
connective(some(V, _, C), [C], Bd, Bd1) :- add_names(V, Bd, Bd1).
connective(some(V, C), [C], Bd, Bd1) :- add_names(V, Bd, Bd1).
connective(all(V, _, C), [C], Bd, Bd1) :- add_names(V, Bd, Bd1).
connective(all(V, C), [C], Bd, Bd1) :- add_names(V, Bd, Bd1).
connective(findall_known(V, C, _), [C], Bd, Bd1) :- add_names(V, Bd, Bd1).
connective(kwhether(C), [C], Bd, Bd).
connective(know(C), [C], Bd, Bd).
connective(true, [], Bd, Bd).
connective(false, [], Bd, Bd).
connective(interrupts_running, [], Bd, Bd).
connective(haveExecuted(_), [], Bd, Bd).

comparison(C) :-
    functor(C, N, 2),
    memberchk(N, [=, \=, ==, \==, <, >, =<, >=, =:=, =\=]).

defined_goal(C) :-
    catch(predicate_property(user:C, defined), _, fail),
    !.
defined_goal(C) :-
    catch(predicate_property(user:C, visible), _, fail),
    \+ catch(predicate_property(user:C, undefined), _, fail),
    !.

reads_fluent(T, _) :-
    var(T),
    !,
    fail.
reads_fluent(T, _) :-
    fluent_term(T),
    !.
reads_fluent(T, Bound) :-
    compound(T),
    T =.. [_|Args],
    member(A, Args),
    reads_fluent(A, Bound),
    !.

looks_like_fluent(Bound, T) :-
    callable(T),
    \+ is_list(T),
    \+ memberchk(T, [true, false, []]),
    \+ bound_name(T, Bound).

                 /*******************************
                 *     DECLARATIONS             *
                 *******************************/

poss_finding(finding(Where, Text)) :-
    current_predicate(user:prim_action/1),
    clause(user:prim_action(A), _, Ref),
    callable(A),
    \+ exogenous_action(A),
    \+ has_poss(A),
    ( clause_location(Ref, Where) -> true ; Where = none ),
    functor(A, N, Ar),
    (   user_defined(pos/2)
    ->  Hint = " (pos/2 is defined: did you mean poss/2?)"
    ;   Hint = ""
    ),
    format(string(Text), "action ~q has no precondition: no poss/2 clause for ~q~w",
           [A, N/Ar, Hint]).

% The most general form is asked: `poss(A, true) :- exog_action(A).` is
% no precondition of every action. An error in a body counts as a yes.
has_poss(A) :-
    current_predicate(user:poss/2),
    functor(A, N, Ar),
    functor(G, N, Ar),
    catch(once(user:poss(G, _)), _, true),
    !.

initially_finding(finding(Where, Text)) :-
    member(Decl, [prim_fluent, fun_fluent, rel_fluent]),
    current_predicate(user:Decl/1),
    Head =.. [Decl, F],
    clause(user:Head, _, Ref),
    callable(F),
    \+ has_initially(F),
    ( clause_location(Ref, Where) -> true ; Where = none ),
    functor(F, N, Ar),
    format(string(Text), "fluent ~q has no initial value: no initially/2 clause for ~q",
           [F, N/Ar]).

has_initially(F) :-
    current_predicate(user:initially/2),
    functor(F, N, Ar),
    functor(G, N, Ar),
    catch(once(user:initially(G, _)), _, true),
    !.

% A predicate of the application one letter away from one the daemon reads.
near_miss_finding(finding(Where, Text)) :-
    findall(PI, domain_predicate(PI), Known),
    user_defined(N/A),
    \+ memberchk(N/A, Known),
    similar_names(N/A, Known, Similar),
    include([_/A1]>>(A1 =:= A), Similar, [Near|_]),
    functor(Head, N, A),
    (   catch(clause(user:Head, _, Ref), _, fail),
        clause_location(Ref, Where)
    ->  true
    ;   Where = none
    ),
    format(string(Text), "~q is not read by indigologd: did you mean ~q?", [N/A, Near]).

                 /*******************************
                 *     CONTROLLERS              *
                 *******************************/

%!  controllers(-Controllers:list, -Open:boolean) is det.
%
%   Controllers are the controllers the application offers:
%   `proc(control(X), _)` and `proc(mainControl(X), _)` give X. Open is
%   true when the application also decides in its own code (a main/0 of
%   its own, which may read `controller/1`), so that any name may be one.
controllers(Controllers, Open) :-
    findall(C, ( current_predicate(user:proc/2),
                 catch(clause(user:proc(P, _), _), _, fail),
                 nonvar(P),
                 controller_name(P, C) ), Cs),
    list_to_set(Cs, Controllers),
    (   user_defined(main/0)
    ->  Open = true
    ;   Open = false
    ).

controller_name(control(C), C) :- nonvar(C).
controller_name(mainControl(C), C) :- nonvar(C).

%!  controller_offered(+Text) is semidet.
%
%   The controller written Text (as given to --controller) is one the
%   application offers, or it may be (see controllers/2): a main/0 of the
%   application, or a predicate of that name (an entry point).
controller_offered(Text) :-
    catch(term_string(C, Text), _, fail),
    controllers(Cs, Open),
    (   Open == true
    ->  true
    ;   member(C0, Cs), C0 =@= C
    ->  true
    ;   atom(C),
        user_defined(C/0)
    ).
