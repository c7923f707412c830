:- module(legacy, []).
/** <module> The compatibility layer for legacy applications

Applications written for the 2002-2015 system and for its 2024-25 release
run unchanged: their main files load the system by path or with dir/2
(loader.pl), call the library of the old lib/ unqualified (lib/tools.pl,
imported into `user`), name the standard devices (devices.pl), start
their program with indigolog/1 and main/0 (entry.pl), or bring their own
execute/2 as the vanilla interpreter wanted (vanilla.pl).

indigologd loads this file with one line; deleting prolog/legacy/ and
that line leaves the daemon without legacy support and nothing else
changed.
*/

:- use_module(library(filesex), [directory_file_path/3]).
:- use_module(library(lists), [member/2]).
:- use_module(loader, []).
:- use_module(entry, []).
:- use_module(devices, []).
:- use_module(vanilla, []).
:- use_module(agent, []).
% The library of the old lib/ and the entry points, imported into `user`.
% An application may define one of these itself (main_ecl.pl's
% type_prolog(ecl)): an import into `user` made by use_module gives way to
% the application's definition (a weak import), but an import restored from
% a saved state does not (SWI-Prolog 9.0.4: "No permission to redefine
% imported_procedure"). So the build's saved state (daemon/prolog/
% save_state.pl) is made without them, and a start from it makes them
% then, as a start from the sources does here. The state holds the two
% libraries compiled, imported nowhere (compile_libraries/0): a start
% makes only the imports (compiling them was ~13 ms of each start).
import_into_user :-
    old_libraries(Libraries),
    forall(member(Library, Libraries), user:use_module(Library)),
    legacy_file(entry, Entry),
    legacy_file(devices, Devices),
    user:use_module(Entry, [indigolog/0, indigolog/1]),
    user:use_module(Devices, [device_manager/4]).

compile_libraries :-
    old_libraries(Libraries),
    forall(member(Library, Libraries), use_module(Library, [])).

% The old lib/'s files imported into user: tools.pl and ecl.pl.
old_libraries([Tools, Ecl]) :-
    legacy_file('lib/tools', Tools),
    legacy_file('lib/ecl', Ecl).

legacy_file(Name, Path) :-
    legacy_dir(Dir),                    % restored: no load context to resolve paths by
    directory_file_path(Dir, Name, Path).

:- dynamic legacy_dir/1.
:- prolog_load_context(directory, Dir), retractall(legacy_dir(_)), assertz(legacy_dir(Dir)).

:- (   current_prolog_flag(indigologd_saving_state, true)
   ->  compile_libraries
   ;   import_into_user
   ).
:- initialization(import_into_user, restore).

% gexec/2 meant what each generation's transfinal-ext.pl made of it.
:- multifile transfinal:legacy_semantics/2.
transfinal:legacy_semantics(gexec, G) :-
    legacy_loader:generation(G).
