:- module(domain_names,
          [ construct_term/1,         % +T
            program_term_kind/2,      % +T, -Kind
            builtin_action/1,         % +A
            declared_action/1,        % +A
            exogenous_action/1,       % +A
            procedure_term/1,         % +T
            fluent_term/1,            % +T
            rel_fluent_term/1,        % +T
            domain_predicate/1,       % ?Name/Arity
            user_defined/1,           % ?Name/Arity
            clause_location/2,        % +Ref, -Where
            similar_names/3,          % +Name/Arity, +Candidates, -Similar
            known_program_names/1,    % -Names
            known_fluent_names/1,     % -Names
            strip_wrappers/2          % +E, -E1
          ]).
/** <module> What the names of an application are

Shared by `--check` (app_check.pl) and the explanation of a failed run
(why_failed.pl): whether a term is a construct of the transition system,
an action, a procedure or a fluent of the domain (module `user`), where a
clause was written, and which known names a misspelt one is close to.

The constructs are not listed here: they are the terms the transition
system has trans/4 or final/2 clauses for (transfinal's construct/1 facts
and the heads of its trans_c/4 and final_c/2 clauses), so a construct added
there is known here without a second list.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module('../transfinal/transfinal', []).
:- use_module('../eval/projector', []).

%!  construct_term(+T) is semidet.
%
%   T is a construct of the transition system (its form has trans/4 or
%   final/2 clauses in module transfinal).
construct_term(T) :-
    callable(T),
    construct_pattern(P),
    \+ \+ P = T,
    !.
construct_term(T) :-
    T == [].

construct_pattern(P) :-
    catch(transfinal:construct(P), _, fail).
construct_pattern(P) :-
    catch(clause(transfinal:trans_c(P, _, _, _), _), _, fail),
    nonvar(P).
construct_pattern(P) :-
    catch(clause(transfinal:final_c(P, _), _), _, fail),
    nonvar(P).

%!  program_term_kind(+T, -Kind) is det.
%
%   Kind is what T is as a program: `construct`, `procedure`, `action`,
%   `unknown` (none of these) or `variable`.
program_term_kind(T, Kind) :-
    term_kind(T, Kind0),
    !,
    Kind = Kind0.

term_kind(T, variable) :-
    var(T).
term_kind(T, construct) :-
    construct_term(T).
term_kind(T, procedure) :-
    procedure_term(T).
term_kind(T, action) :-
    (   declared_action(T)
    ;   exogenous_action(T)
    ;   builtin_action(T)
    ).
term_kind(_, unknown).

%!  builtin_action(+A) is semidet.
%
%   A is an action of the system itself (set/unset, the cycle's own).
builtin_action(set(_)).
builtin_action(unset(_)).
builtin_action(A) :-
    catch(projector:system_action(A), _, fail).

%!  declared_action(+A) is semidet.
%
%   Some prim_action/1 clause is about A's name and arity. The most
%   general form is asked (so catch-all clauses such as
%   `prim_action(A) :- exog_action(A).` are seen through); a clause body
%   that raises an error counts as a yes.
declared_action(A) :-
    declares(prim_action, A).

%!  exogenous_action(+A) is semidet.
%
%   Some exog_action/1 clause is about A's name and arity.
exogenous_action(A) :-
    declares(exog_action, A).

declares(Declaration, A) :-
    callable(A),
    current_predicate(user:Declaration/1),
    functor(A, Name, Arity),
    functor(General, Name, Arity),
    Head =.. [Declaration, General],
    catch(once(user:Head), _, true),
    !.

%!  procedure_term(+T) is semidet.
%
%   The domain has a proc/2 clause for T's name and arity.
procedure_term(T) :-
    callable(T),
    current_predicate(user:proc/2),
    functor(T, Name, Arity),
    functor(General, Name, Arity),
    catch(clause(user:proc(General, _), _), _, fail),
    !.

%!  fluent_term(+T) is semidet.
%
%   T has the name and arity of a fluent the domain declares
%   (prim_fluent/1, fun_fluent/1 or rel_fluent/1).
fluent_term(T) :-
    callable(T),
    member(Decl, [prim_fluent, fun_fluent, rel_fluent]),
    declares(Decl, T),
    !.

%!  rel_fluent_term(+T) is semidet.
%
%   T names a relational (true/false) fluent.
rel_fluent_term(T) :-
    declares(rel_fluent, T).

%!  domain_predicate(?PI) is nondet.
%
%   PI is a predicate an application defines for the daemon to read.
domain_predicate(PI) :-
    member(PI, [ prim_action/1, exog_action/1, poss/2, proc/2, prim_fluent/1,
                 fun_fluent/1, rel_fluent/1, initially/2, causes_val/4,
                 causes_true/3, causes_false/3, senses/2, senses/5,
                 sensing_action/2, forget/2, cache/1, how_to_execute/3,
                 translateExogAction/2, translateSensing/3, exog_occurs/1,
                 execute/2, roll_parameters/3, actionNum/2, server_port/1,
                 em_address/2, load_device/3, load_devices/1, main/0,
                 controller/1, settles/2, rejects/5, sensing/2,
                 translate_sensing/3, translate_exog/2, causes/4,
                 load_environment/0, exog_occurs/2, server_host/1,
                 mqtt_subscribe/1, mqtt_action/3 ]).

%!  user_defined(?PI) is nondet.
%
%   PI is a predicate with clauses loaded from the application's files
%   into module `user` (not imported, not a system predicate).
user_defined(Name/Arity) :-
    current_predicate(user:Name/Arity),
    functor(Head, Name, Arity),
    \+ predicate_property(user:Head, imported_from(_)),
    predicate_property(user:Head, file(_)).

%!  clause_location(+Ref, -Where) is semidet.
%
%   Where is `File:Line` of the clause Ref.
clause_location(Ref, File:Line) :-
    clause_property(Ref, file(File)),
    clause_property(Ref, line_count(Line)),
    !.

%!  similar_names(+Name/Arity, +Candidates, -Similar) is det.
%
%   Similar are the Candidates (Name/Arity) whose name is at edit
%   distance 1 or 2 from Name (1 for short names), closest first, the
%   same arity before others.
similar_names(Name/Arity, Candidates, Similar) :-
    atom_length(Name, L),
    ( L =< 4 -> Max = 1 ; Max = 2 ),
    findall(D-P, ( member(P, Candidates),
                   P = N/A,
                   N \== Name,
                   edit_distance(Name, N, D0),
                   D0 =< Max,
                   ( A =:= Arity -> D = D0 ; D is D0 + 0.5 ) ),
            Pairs0),
    sort(Pairs0, Pairs1),
    pairs_values(Pairs1, Similar0),
    list_to_set(Similar0, Similar).

edit_distance(A, B, D) :-
    atom_codes(A, As),
    atom_codes(B, Bs),
    length(Bs, NB),
    numlist(0, NB, Row0),
    foldl(lev_row(Bs), As, Row0-1, Row-_),
    last(Row, D).

lev_row(Bs, A, Prev-I, Row-I1) :-
    I1 is I + 1,
    Prev = [P0|_],
    C0 is P0 + 1,
    lev_cells(Bs, A, Prev, C0, Cells),
    Row = [C0|Cells].

lev_cells([], _, _, _, []).
lev_cells([B|Bs], A, [Diag, Up|Prev], Left, [C|Cs]) :-
    ( A =:= B -> Cost = 0 ; Cost = 1 ),
    C is min(min(Up + 1, Left + 1), Diag + Cost),
    lev_cells(Bs, A, [Up|Prev], C, Cs).

%!  known_program_names(-Names) is det.
%
%   Names (Name/Arity) of the domain's actions and procedures and of the
%   constructs.
known_program_names(Names) :-
    findall(N/A, ( member(Decl-Arg, [prim_action-1, exog_action-1, proc-1]),
                   declared_head(Decl, Arg, T),
                   functor(T, N, A) ), Ns1),
    findall(N/A, ( construct_pattern(P), functor(P, N, A), atom(N),
                   sub_atom(N, 0, 1, _, C), char_type(C, alpha) ), Ns2),
    append(Ns1, Ns2, Ns),
    sort(Ns, Names).

%!  known_fluent_names(-Names) is det.
%
%   Names (Name/Arity) of the domain's fluents.
known_fluent_names(Names) :-
    findall(N/A, ( member(Decl, [prim_fluent, fun_fluent, rel_fluent]),
                   declared_head(Decl, 1, T),
                   functor(T, N, A) ), Ns),
    sort(Ns, Names).

% declared_head(+Decl, +Arg, -T): T is the Arg-th argument of a head of a
% clause of Decl (prim_action/1, proc/2, ...), when not a variable.
declared_head(Decl, Arg, T) :-
    (   Decl == proc
    ->  Arity = 2
    ;   Arity = 1
    ),
    current_predicate(user:Decl/Arity),
    functor(Head, Decl, Arity),
    catch(clause(user:Head, _), _, fail),
    arg(Arg, Head, T),
    callable(T).

%!  strip_wrappers(+E, -E1) is det.
%
%   E1 is E as its author wrote it: the internal forms the transition
%   system makes while running (a search's follow/5, gexec_run/2) are
%   replaced by the program they stand for.
strip_wrappers(E, E) :-
    var(E),
    !.
strip_wrappers(follow(E, _, _, _, _), E1) :-
    !,
    strip_wrappers(E, E1).
strip_wrappers(gexec_run(C, E), gexec(C, E1)) :-
    !,
    strip_wrappers(E, E1).
strip_wrappers(E, E1) :-
    compound(E),
    !,
    compound_name_arguments(E, F, Args),
    maplist(strip_wrappers, Args, Args1),
    compound_name_arguments(E1, F, Args1).
strip_wrappers(E, E).
