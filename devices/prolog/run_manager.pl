/*  run_manager.pl: runs a legacy Prolog device manager, unchanged, as a
    device of indigologd.

        swipl run_manager.pl -- MANAGER.pl host=H port=P [key=value ...]
        swipl run_manager.pl -- MANAGER.pl --host H --port P [--debug N]

    MANAGER.pl is a device manager written for the 2002-2015 system (it
    does `:- include(env_gen)`, or `include('../../Env/env_gen')`, and
    defines name_dev/1, initializeInterfaces/1, finalizeInterfaces/1,
    execute/4, handle_stream/1) or for the 2024-25 one (`:- include(dev_gen)`,
    defining name_dev/1, initialize_interfaces/0, finalize_interfaces/0,
    execute/3). Its includes and loads of the legacy system files (env_gen,
    dev_gen, lib/systemvar, lib/eclipse_swi, config.pl, lib/common.pl,
    lib/utils.pl, ...) are served by indigologd's own implementations in
    this directory, whatever the path they are named by; then `start`
    runs, as the old command lines (`-e start`, `-t start`) did.

    No code of the old systems is used: env_gen.pl, dev_gen.pl and
    device_lib.pl are indigologd's, written from the documented behaviour.
*/

:- initialization(run_manager_main, main).

:- dynamic user:indigologd_device_args/1.

user:file_search_path(indigologd_devices, Dir) :-
    source_file(run_manager_main, File),
    file_directory_name(File, Dir).

:- load_files(user:device_lib, [if(not_loaded)]).

%   A legacy system file a device manager names, by the base name of the
%   path it uses (any prefix, with or without .pl), and what serves it:
%   one of ours, or nothing (its predicates are in device_lib.pl already).
legacy_system_file(env_gen, env_gen).
legacy_system_file(dev_gen, dev_gen).
legacy_system_file(systemvar, none).
legacy_system_file(eclipse_swi, none).
legacy_system_file(common, none).
legacy_system_file(utils, none).
legacy_system_file(config, none).

served_file(Spec, Ours) :-
    (   atom(Spec) ; string(Spec) ),
    file_base_name(Spec, Base0),
    file_name_extension(Base, Ext, Base0),
    memberchk(Ext, ['', pl]),
    legacy_system_file(Base, Ours).

served_directive(Spec, Directive) :-
    served_file(Spec, Ours),
    (   Ours == none
    ->  Directive = true
    ;   Directive = include(indigologd_devices(Ours))
    ).

user:term_expansion((:- include(Spec)), (:- Directive)) :-
    served_directive(Spec, Directive).
user:term_expansion((:- Load), (:- Directive)) :-
    Load =.. [Name, Spec|_],
    memberchk(Name, [consult, ensure_loaded, use_module, load_files]),
    served_directive(Spec, Directive).
user:term_expansion((:- List), (:- Directives)) :-
    is_list(List),
    List \== [],
    include(served_file_spec, List, [_|_]),
    maplist(served_or_consult, List, Goals),
    goals_conj(Goals, Directives).

served_file_spec(Spec) :- served_file(Spec, _).

served_or_consult(Spec, Goal) :-
    (   served_directive(Spec, Goal0)
    ->  (   Goal0 = include(Ours) -> Goal = ensure_loaded(Ours) ; Goal = Goal0 )
    ;   Goal = consult(Spec)
    ).

goals_conj([G], G) :- !.
goals_conj([G|Gs], (G, C)) :- goals_conj(Gs, C).

run_manager_main :-
    current_prolog_flag(argv, Argv),
    (   Argv = [Manager|Args]
    ->  true
    ;   format(user_error, "usage: swipl run_manager.pl -- MANAGER.pl host=H port=P ...~n", []),
        halt(2)
    ),
    retractall(user:indigologd_device_args(_)),
    assertz(user:indigologd_device_args(Args)),
    absolute_file_name(Manager, File, [file_type(prolog), access(read), file_errors(fail)]),
    !,
    (   catch(load_files(user:File, []), Error,
              ( print_message(error, Error), fail ))
    ->  true
    ;   format(user_error, "indigologd device: cannot load ~w~n", [File]),
        halt(2)
    ),
    (   current_predicate(user:start/0)
    ->  catch(user:start, Error2, ( print_message(error, Error2), halt(1) ))
    ;   format(user_error, "indigologd device: ~w defines no device manager (no env_gen/dev_gen start)~n",
               [File]),
        halt(2)
    ),
    halt(0).
run_manager_main :-
    current_prolog_flag(argv, [Manager|_]),
    format(user_error, "indigologd device: no readable device manager ~w~n", [Manager]),
    halt(2).
