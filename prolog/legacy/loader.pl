:- module(legacy_loader,
          [ legacy_component/2,       % +Spec, -Component
            component_file/2,         % ?Component, -File
            config_dir/2,             % +Name, -File
            component_loaded/1,       % ?Component
            loaded_by/2,              % ?Component, ?File
            legacy_library/2,         % +Name, -File
            generation/1              % -Generation
          ]).
/** <module> Loading legacy main files unchanged

Main files of the 2002-2015 system load the system by relative path
(`:- consult('../../Interpreters/indigolog')`, `:- include('../../lib/systemvar')`,
`:- ['../../Env/dev_managers']`, ...); those of the 2024-25 system load
`config.pl` and then `:- dir(Name, F), consult(F)`. Both kinds of loads are
recognized here by the last components of the path, whatever prefix they
carry and whether the file exists, and are resolved to indigologd's own
components: a file of prolog/legacy/system/ (or our own prolog/legacy/lib/
library) loaded once into `user`. Every other file loads as usual, relative
to the file that names it.

Once the legacy system is loaded, clauses of one predicate spread over a
file are no warning (legacy loaders never complained). In the
application's files `:- initialization(main)` and `:- main` do not run
main/0, which would ask for a controller on stdin: the controller comes
from the daemon's command line.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).

:- dynamic loaded_component/1, loader/2, generation_seen/1.

%!  legacy_component(+Spec, -Component) is semidet.
%
%   Spec (an atom or string naming a file, as a load directive gives it)
%   names the legacy system Component: `indigolog`, `transfinal`,
%   `vanilla`, `env_man`, `dev_managers`, `eval_bat`, `eval_know`,
%   `systemvar`, `config`, `alpha_star` or `flux` (the FLUX interpreter,
%   `Interpreters/flux/flux`, and its CHR file `fluent.chr`).
legacy_component(Spec, Component) :-
    \+ own_file(Spec),
    spec_parts(Spec, Parts),
    append(_, [Dir, Name], Parts),
    downcase_atom(Dir, LowerDir),
    system_file(LowerDir, Name, Component),
    !.

%   The files of this layer stand for the system files: never replaced.
own_file(Spec) :-
    atom(Spec),
    is_absolute_file_name(Spec),
    module_property(legacy_loader, file(Here)),
    file_directory_name(Here, Dir),
    atom_concat(Dir, /, Prefix),
    sub_atom(Spec, 0, _, _, Prefix).

spec_parts(Spec, Parts) :-
    (   atom(Spec) -> Atom = Spec
    ;   string(Spec) -> atom_string(Atom, Spec)
    ),
    file_name_extension(Base, Ext, Atom),
    memberchk(Ext, ['', pl, chr]),
    atomic_list_concat(Parts, /, Base).

%   system_file(Directory, Name, Component): the files of both
%   distributions, by their directory (lower case) and base name.
system_file(lib,          systemvar,              systemvar).
system_file(lib,          common,                 systemvar).
system_file(lib,          tools_swi,              systemvar).
system_file(lib,          eclipse_swi,            systemvar).
system_file(lib,          utils,                  systemvar).
system_file(lib,          alpha_star,             alpha_star).
system_file(interpreters, indigolog,              indigolog).
system_file(interpreters, indigolog_plain,        vanilla).
system_file(interpreters, transfinal,             transfinal).
system_file(interpreters, 'indigolog-vanilla_swi', vanilla).
system_file(interpreters, 'indigolog-vanilla_ecl', vanilla).
system_file(interpreters, 'indigolog-vanilla',    vanilla).
system_file(interpreters, indigolog_vanilla,      vanilla).
system_file(flux,         flux,                   flux).
system_file(flux,         fluent,                 flux).
system_file(env,          env_man,                env_man).
system_file(env,          dev_managers,           dev_managers).
system_file(devices,      env_man,                env_man).
system_file(devices,      dev_managers,           dev_managers).
system_file(eval,         evalbat,                eval_bat).
system_file(eval,         eval_bat,               eval_bat).
system_file(eval,         evalknow,               eval_know).
system_file(eval,         eval_know,              eval_know).
system_file('..',         config,                 config).

%!  component_file(?Component, -File) is nondet.
%
%   File is the absolute path of the file that stands for Component.
component_file(Component, File) :-
    component_path(Component, Relative),
    module_property(legacy_loader, file(Here)),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, Relative, File).

component_path(alpha_star, 'lib/alpha_star.pl') :- !.
component_path(Component, Path) :-
    component(Component),
    atomic_list_concat([system, /, Component, '.pl'], Path).

component(systemvar).
component(config).
component(indigolog).
component(transfinal).
component(vanilla).
component(env_man).
component(flux).
component(dev_managers).
component(eval_bat).
component(eval_know).

%!  config_dir(+Name, -File) is semidet.
%
%   dir/2 of the 2024-25 `config.pl`: File is the file standing for the
%   component the configuration calls Name. Fails for names it never had.
config_dir(Name, File) :-
    atom(Name),
    config_name(Name, Component),
    !,
    note_generation(gen2024),
    component_file(Component, File).

config_name(indigolog,       indigolog).
config_name(indigolog_plain, vanilla).
config_name(indigolog_vanilla, vanilla).
config_name(transfinal,      transfinal).
config_name(eval_bat,        eval_bat).
config_name(evalbat,         eval_bat).
config_name(eval_know,       eval_know).
config_name(evalknow,        eval_know).
config_name(env_man,         env_man).
config_name(env_manager,     env_man).
config_name(dev_managers,    dev_managers).
config_name(utils,           systemvar).
config_name(tools,           systemvar).
config_name(common,          systemvar).
config_name(systemvar,       systemvar).
config_name(alpha_star,      alpha_star).

%!  generation(-Generation) is semidet.
%
%   The application loaded the legacy system of Generation: `gen2002`
%   (the 2002-2015 tree, by path) or `gen2024` (the 2024-25 tree, by
%   dir/2 of its config.pl); the first one named counts. Fails for an
%   application that loads neither. Where the two systems gave a construct
%   different meanings (gexec/2), the application gets its own.
generation(G) :-
    generation_seen(G0),
    !,
    G = G0.

note_generation(G) :-
    (   generation_seen(_)
    ->  true
    ;   assertz(generation_seen(G))
    ).

%!  component_loaded(?Component) is nondet.
%
%   Component has been loaded (its file's directives have run).
component_loaded(Component) :-
    loaded_component(Component).

%!  loaded_by(?Component, ?File) is nondet.
%
%   The file File (being) loaded named the system Component.
loaded_by(Component, File) :-
    loader(Component, File).

note_loader(Component) :-
    (   prolog_load_context(source, File),
        \+ loader(Component, File)
    ->  assertz(loader(Component, File))
    ;   true
    ).

%   Called by the files of system/ when they load.
:- public note_component/1.
note_component(Component) :-
    (   loaded_component(Component)
    ->  true
    ;   assertz(loaded_component(Component))
    ).

%   Called by system/eval_know.pl: the possible-values projector, when
%   indigologd has it.
:- public select_projector/1.
select_projector(Name) :-
    (   projector_available(Name)
    ->  projector:set_projector(Name)
    ;   print_message(warning, format("legacy: the ~w projector is not available; \c
                                       keeping ~w", [Name, bat]))
    ).

projector_available(Name) :-
    current_module(projector),
    module_property(projector, file(File)),
    file_directory_name(File, Dir),
    atomic_list_concat([Dir, /, Name, '.pl'], Path),
    exists_file(Path).

                 /*******************************
                 *            HOOKS             *
                 *******************************/

:- multifile user:prolog_load_file/2.

% consult/1, ensure_loaded/1, [F], load_files/2 of a system file, by the
% application's files (module user; libraries load into their own).
user:prolog_load_file(user:Spec, _Options) :-
    legacy_component(Spec, Component),
    note_generation(gen2002),
    load_component(Component).

% The 2002-2015 lib/systemvar.pl made lib/ a library directory, so
% applications load its libraries as library(Name): ours stand for them.
user:prolog_load_file(user:library(Name), _Options) :-
    atom(Name),
    legacy_library(Name, File),
    load_files(user:File, [if(not_loaded), silent(true)]).

%!  legacy_library(+Name, -File) is semidet.
%
%   library(Name) is a library of the legacy lib/ directory; File is the
%   file of ours that stands for it.
legacy_library(Name, File) :-
    library_file(Name, Relative),
    module_property(legacy_loader, file(Here)),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, Relative, File).

library_file(libgraph,   'lib/libgraph.pl').
library_file(alpha_star, 'lib/alpha_star.pl').
library_file(tools_ecl,  'lib/tools.pl').

load_component(Component) :-
    note_loader(Component),
    component_file(Component, File),
    load_files(user:File, [if(not_loaded), silent(true)]).

:- multifile user:term_expansion/2.

% include/1 of a system file, and the directives of a legacy main file
% that would run or prompt at load time (in the application's files:
% module user).
user:term_expansion((:- Directive), Expanded) :-
    prolog_load_context(module, user),
    legacy_directive(Directive, Expanded).

legacy_directive(include(Spec), (:- legacy_loader:include_component(Component))) :-
    legacy_component(Spec, Component),
    note_generation(gen2002).
legacy_directive(initialization(Goal), []) :-
    entry_goal(Goal).
legacy_directive(initialization(Goal, _When), []) :-
    entry_goal(Goal).
legacy_directive(main, []).
legacy_directive(set_flag(Flag, Value), (:- legacy_ecl:set_flag(Flag, Value))) :-
    ecl_flag(Flag).

%   ECLiPSe's compiler flags, which ECLiPSe main files set (SWI-Prolog's
%   set_flag/2 of any other flag is the application's own counter).
ecl_flag(debug_compile).
ecl_flag(variable_names).
ecl_flag(occur_check).
ecl_flag(print_depth).
ecl_flag(gc).
ecl_flag(gc_policy).
ecl_flag(macro_expansion).
ecl_flag(goal_expansion).
ecl_flag(prefer_rationals).
ecl_flag(all_dynamic).
ecl_flag(debugging).

:- public include_component/1.
include_component(Component) :-
    load_component(Component).

%   The goals that start an application by hand: the daemon runs it, in
%   whatever order the file loads the system and calls them.
entry_goal(main).
entry_goal(user:main).

%   A file that loads the legacy system is being loaded (or was).
legacy_source :-
    loaded_component(_).

:- multifile user:message_hook/3.

% The legacy files spread the clauses of a predicate over a file and
% their loaders never complained: no warning for that once the legacy
% system is loaded. Every other warning is printed as usual.
user:message_hook(discontiguous(_, _), warning, _Lines) :-
    legacy_source.

% An application may define a predicate the legacy system gave it (its
% own now/1, domain/2 or type_prolog/1): its definition wins, quietly, as
% it did when the system's clauses and the application's met in `user`.
user:message_hook(ignored_weak_import(user, Module:_), warning, _Lines) :-
    quiet_library(Module).

% The modules of this layer whose predicates stand for the legacy
% system's in `user` (main_ecl.pl's own type_prolog(ecl), init/0, ...).
quiet_library(legacy_eval).
quiet_library(legacy_tools).
quiet_library(legacy_ecl).
quiet_library(legacy_flux).
quiet_library(legacy_agent).

                 /*******************************
                 *           dir/2              *
                 *******************************/

:- multifile user:dir/2.
:- dynamic user:dir/2.

user:dir(Name, File) :-
    config_dir(Name, File).
