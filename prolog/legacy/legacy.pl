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

:- use_module(loader, []).
:- use_module(entry, []).
:- use_module(devices, []).
:- use_module(vanilla, []).
:- use_module(agent, []).
:- user:use_module(lib/tools).
:- user:use_module(lib/ecl).
:- user:use_module(entry, [indigolog/0, indigolog/1]).
:- user:use_module(devices, [device_manager/4]).

% gexec/2 meant what each generation's transfinal-ext.pl made of it.
:- multifile transfinal:legacy_semantics/2.
transfinal:legacy_semantics(gexec, G) :-
    legacy_loader:generation(G).
