/*  Main file of the vanilla room (tests/legacy/gen2002/Examples/
    VanillaRoom) for SWI-Prolog: the vanilla interpreter, the domain and
    the entry points (entry.pl). Written for indigologd's tests.
*/
:- ['../../Interpreters/indigolog-vanilla_swi'].
:- consult(room).
:- consult(entry).
