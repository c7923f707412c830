/*  Stands for the 2024-25 config.pl: dir/2 is prolog/legacy/loader.pl,
    always loaded.
*/
:- legacy_loader:note_component(config).
