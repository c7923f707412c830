/*  Stands for the legacy system library (lib/systemvar.pl, common.pl,
    tools_swi.pl; 2024-25 lib/utils.pl): prolog/legacy/lib/tools.pl, always
    loaded.
*/
:- legacy_loader:note_component(systemvar).
