/*  Stands for the legacy transition system (Interpreters/transfinal.pl):
    indigologd's prolog/transfinal/ is always loaded.
*/
:- legacy_loader:note_component(transfinal).
