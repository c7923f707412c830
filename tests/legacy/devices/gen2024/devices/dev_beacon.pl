/* A device manager in the 2024-25 style (written for indigologd's tests):
   the core comes from dev_gen; this file gives name_dev/1,
   initialize_interfaces/0, finalize_interfaces/0 and execute/3.

   look(N) answers on for floors 2 and 5, off otherwise; executing look(3)
   also reports the exogenous event `heat`, before the outcome.
*/
:- include(dev_gen).      % INCLUDE THE CORE OF THE DEVICE MANAGER
:- ['../config.pl'].
:- use_module('../lib/utils.pl').

name_dev(beacon).

:- set_option(log_level, 1).

initialize_interfaces :- logging(info(1), "Beacon ready").
finalize_interfaces :- logging(info(1), "Beacon closing").

execute(look(N), _, S) :- !,
        (N == 3 -> report_exog(heat) ; true),
        (memberchk(N, [2, 5]) -> S = on ; S = off).
execute(A, _, ok) :-
        logging(action, "EXECUTE ACTION: ~w", [A]).
