/*  Stands for the legacy interpreter (2002-2015 Interpreters/indigolog.pl,
    2024-25 interpreters/indigolog.pl), loaded into module user: the
    transition system and the main cycle are indigologd's own; the
    application gets the system exogenous actions, which its own
    exog_action/1 clauses extend. The domain's predicates may be defined
    in more than one of the application's files (main file and domain
    file), as the legacy interpreter allowed. load_environment/3, the
    older name of load_device/3, asks for devices too.
*/
:- legacy_loader:note_component(indigolog).

:- multifile
    prim_action/1, exog_action/1, prim_fluent/1, fun_fluent/1, rel_fluent/1,
    poss/2, initially/2, causes_val/4, causes_true/3, causes_false/3,
    causes/4, settles/5, rejects/5, senses/1, senses/2, senses/5, proc/2,
    load_device/3.
:- discontiguous exog_action/1.
exog_action(A) :- legacy_entry:system_exog_action(A).

% Main files of the manual's time name their devices load_environment/3.
load_device(Env, Command, Address) :-
    legacy_devices:environment_device(Env, Command, Address).
% What the interpreter gave the application in user: domain/2, getdomain/2,
% rdomain/2, holds/2, now/1, currently/2.
:- use_module('../lib/eval').
