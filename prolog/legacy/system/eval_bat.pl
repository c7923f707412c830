/*  Stands for the legacy basic-action-theory projector (Eval/evalbat.pl,
    eval/eval_bat.pl): indigologd's bat projector, the default.
*/
:- legacy_loader:note_component(eval_bat).
% What the evaluator gave the application in user: domain/2, getdomain/2,
% rdomain/2, holds/2, now/1, currently/2.
:- use_module('../lib/eval').
