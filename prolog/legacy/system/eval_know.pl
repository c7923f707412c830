/*  Stands for the legacy possible-values projector (Eval/eval_know.pl,
    eval/eval_know.pl): indigologd's know projector, selected here.
*/
:- legacy_loader:note_component(eval_know).
:- legacy_loader:select_projector(know).
% What the evaluator gave the application in user: domain/2, getdomain/2,
% rdomain/2, holds/2, now/1, currently/2.
:- use_module('../lib/eval').
