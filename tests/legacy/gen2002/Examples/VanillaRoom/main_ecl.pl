/*  Main file of the vanilla room for ECLiPSe, as the 2002-2015
    Elevator-Vanilla main1_ecl.pl ... main5_ecl.pl: it loads the vanilla
    interpreter's ECLiPSe file, which is the same interpreter.
    Written for indigologd's tests.
*/
:- ['../../Interpreters/indigolog-vanilla_ecl'].
:- consult(room).
:- consult(entry).
