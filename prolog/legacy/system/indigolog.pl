/*  Stands for the legacy interpreter (2002-2015 Interpreters/indigolog.pl,
    2024-25 interpreters/indigolog.pl), loaded into module user: the
    transition system and the main cycle are indigologd's own; the
    application gets the system exogenous actions, which its own
    exog_action/1 clauses (in its files) extend.
*/
:- legacy_loader:note_component(indigolog).

:- multifile exog_action/1.
:- discontiguous exog_action/1.
exog_action(A) :- legacy_entry:system_exog_action(A).
