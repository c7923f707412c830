/*  Stands for the vanilla interpreter (Interpreters/indigolog-vanilla_swi.pl):
    indigologd's cycle runs the program; the application's own execute/2
    and exog_occurs/1 run in the vanilla device (prolog/legacy/vanilla.pl).
*/
:- legacy_loader:note_component(indigolog).
:- legacy_loader:note_component(vanilla).

:- multifile
    prim_action/1, exog_action/1, prim_fluent/1, fun_fluent/1, rel_fluent/1,
    poss/2, initially/2, causes_val/4, causes_true/3, causes_false/3,
    causes/4, settles/5, rejects/5, senses/1, senses/2, senses/5, proc/2.
exog_action(A) :- legacy_entry:system_exog_action(A).

prim_action(start_interrupts).
prim_action(stop_interrupts).
poss(start_interrupts, true).
poss(stop_interrupts, true).

load_device(vanilla, Command, [Host, Port]) :-
    legacy_vanilla:vanilla_device_command(Host, Port, Command).

how_to_execute(Action, vanilla, Action).
