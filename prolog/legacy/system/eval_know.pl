/*  Stands for the legacy possible-values projector (Eval/eval_know.pl,
    eval/eval_know.pl): indigologd's know projector, selected here.
*/
:- legacy_loader:note_component(eval_know).
:- legacy_loader:select_projector(know).
