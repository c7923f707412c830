% How legacy main files load: system files named by path (any prefix,
% with or without .pl, include/consult/[...]/ensure_loaded), dir/2 of the
% 2024-25 config, the application's own files relative to the file that
% names them, no warnings for spread clauses, no main/0 at load time.
:- use_module('../../../prolog/indigologd').
:- use_module('../../../prolog/legacy/loader').
:- use_module(library(filesex)).
:- use_module(library(readutil)).

:- dynamic tree/1, warning_seen/1.
:- op(400, yfx, #).

:- multifile user:message_hook/3.
user:message_hook(Message, warning, _) :-
    tree(_),
    assertz(warning_seen(Message)),
    fail.

%   A 2002-2015 tree in a fresh directory: Dist/Examples/App/main_swi.pl.
make_tree :-
    tmp_file(legacy, Dist),
    directory_file_path(Dist, 'Examples/App', App),
    make_directory_path(App),
    directory_file_path(Dist, 'Interpreters', Interp),
    make_directory(Interp),
    % an old system file that exists in the tree must not be loaded
    directory_file_path(Interp, 'indigolog.pl', Old),
    write_file(Old, ":- throw(old_interpreter_loaded).\n"),
    directory_file_path(App, 'main_swi.pl', Main),
    write_file(Main, "
:- initialization(main).
:- include('../../lib/systemvar').
:- ['../../Interpreters/indigolog'].
:- consult('../../Interpreters/indigolog.pl').
:- consult(['../../Env/env_man.pl']).
:- ensure_loaded('../../Eval/evalbat').
:- ['../../Env/dev_managers', '../../lib/alpha_star'].
:- consult(domain).
:- [helpers/extra].
:- dynamic main_ran/0.
prim_action(c).
poss(c, true).
main :- assertz(main_ran), read(_).
:- initialization(main).
:- set_option(debug_level, 0).
"),
    directory_file_path(App, 'domain.pl', Domain),
    write_file(Domain, "
prim_action(a).
poss(a, true).
prim_action(b).
poss(b, true).
cell(X#Y) :- between(1, 3, X), between(1, 3, Y).
pathfind_move(X#Y, X1#Y, right) :- X < 3, X1 is X + 1.
pathfind_move(X#Y, X#Y1, up) :- Y < 3, Y1 is Y + 1.
pathfind_move(X#Y, X1#Y, left) :- X > 1, X1 is X - 1.
pathfind_heuristic(X#Y, X1#Y1, H) :- H is abs(X - X1) + abs(Y - Y1).
proc(mainControl(7), [a, b]).
"),
    directory_file_path(App, helpers, Helpers),
    make_directory(Helpers),
    directory_file_path(Helpers, 'extra.pl', Extra),
    write_file(Extra, "helper_loaded.\n"),
    assertz(tree(Main)).

write_file(File, Text) :-
    setup_call_cleanup(open(File, write, S), write(S, Text), close(S)).

load_tree(Errors) :-
    (   tree(Main)
    ->  true
    ;   make_tree,
        tree(Main)
    ),
    indigologd:load_application([Main], Errors).

:- begin_tests(legacy_loader).

test(components_by_path) :-
    forall(member(Spec-C, [ '../../Interpreters/indigolog'-indigolog,
                            "../../Eval/eval_know.pl"-eval_know,
                            'Env/env_man.pl'-env_man,
                            '../../../Eval/evalbat'-eval_bat,
                            '../../lib/systemvar'-systemvar,
                            'lib/alpha_star'-alpha_star,
                            '../../Interpreters/indigolog-vanilla_swi'-vanilla,
                            '../../Interpreters/indigolog-vanilla_ecl'-vanilla,
                            'interpreters/indigolog_plain'-vanilla,
                            '../../Env/dev_managers.pl'-dev_managers,
                            '../../config.pl'-config ]),
           assertion(legacy_component(Spec, C))).

test(own_files_are_not_components) :-
    forall(member(Spec, [elevator, 'lib/elevator', 'indigolog', 'Examples/Interpreters', 'config']),
           assertion(\+ legacy_component(Spec, _))).

test(dir_names_files) :-
    forall(member(Name, [indigolog, eval_bat, eval_know, env_man, dev_managers]),
           ( user:dir(Name, File), assertion(exists_file(File)) )).

% The 2024-25 plain interpreter is the vanilla one: the application's
% execute/2 and exog_occurs/1 run the actions.
test(dir_plain_interpreter_is_vanilla) :-
    user:dir(indigolog_plain, File),
    assertion(sub_atom(File, _, _, 0, 'vanilla.pl')).

test(dir_unknown_name, [fail]) :-
    user:dir(no_such_component, _).

test(main_file_loads) :-
    load_tree(Errors),
    assertion(Errors == []),
    assertion(component_loaded(indigolog)),
    assertion(component_loaded(eval_bat)),
    assertion(component_loaded(systemvar)),
    assertion(user:helper_loaded).

test(no_warnings, [setup(load_tree(_))]) :-
    findall(M, warning_seen(M), Ms),
    assertion(Ms == []).

test(domain_spread_over_main_and_domain_files, [setup(load_tree(_))]) :-
    findall(A, user:prim_action(A), As),
    msort(As, Sorted),
    assertion(Sorted == [a, b, c]).

test(main_not_run_at_load, [setup(load_tree(_))]) :-
    \+ user:main_ran.

test(alpha_star_from_the_tree, [setup(load_tree(_))]) :-
    user:pathfind(1#1, 3#2, Moves),
    assertion(Moves == [right, right, up]).

test(alpha_star_unreachable, [setup(load_tree(_)), fail]) :-
    user:pathfind(1#1, 5#5, _).

test(loading_twice_is_harmless, [setup(load_tree(_))]) :-
    load_tree(Errors),
    assertion(Errors == []),
    user:pathfind(1#1, 1#3, Moves),
    assertion(Moves == [up, up]).

test(system_exogenous_actions, [setup(load_tree(_))]) :-
    forall(member(A, [halt, abort, pause, reset, debug, halt_indi, debug_indi, break_indi, end_indi]),
           assertion(user:exog_action(A))).

test(controller_mainControl, [setup(load_tree(_))]) :-
    indigologd:main_program('7', '', E),
    assertion(E == mainControl(7)).

test(indigolog_records_program, [setup(load_tree(_)), cleanup(retractall(legacy_entry:requested(_)))]) :-
    user:indigolog([a, b, a]),
    indigologd:main_program('', '', E),
    assertion(E == [a, b, a]).

test(syntax_error_keeps_file_line) :-
    tmp_file(bad, Dir),
    make_directory(Dir),
    directory_file_path(Dir, 'main_swi.pl', Main),
    directory_file_path(Dir, 'broken.pl', Broken),
    write_file(Main, ":- ['../../Interpreters/indigolog'].\n:- consult(broken).\n"),
    write_file(Broken, "broken_fact(a).\nbroken_rule(a, true.\n"),
    indigologd:load_application([Main], Errors),
    assertion(Errors = [_|_]),
    Errors = [Text|_],
    assertion(sub_string(Text, _, _, _, "broken.pl:2")).

:- end_tests(legacy_loader).
