/*  Stands for the legacy basic-action-theory projector (Eval/evalbat.pl,
    eval/eval_bat.pl): indigologd's bat projector, the default.
*/
:- legacy_loader:note_component(eval_bat).
