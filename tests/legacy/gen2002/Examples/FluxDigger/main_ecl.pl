/*  Main file of a FLUX agent in the 2002-2015 layout, written for
    ECLiPSe as the Wumpus-FLUX example was: ECLiPSe flags and libraries,
    the system and the FLUX interpreter by relative path, the standard
    virtual_wumpus device, and main/0 a Prolog loop that executes each
    action itself through the environment manager's execute_action/5.
    Written for indigologd's tests (the agent is digger.pl).
*/
:- set_flag(debug_compile, off).
:- set_flag(variable_names, off).

:- lib(scattered).
:- lib(fd).
:- lib(fd_search).
:- use_module(library(tools_ecl)).
:- ['../../lib/systemvar'].

:- ['../../Interpreters/indigolog'].
:- ['../../Interpreters/flux/flux'].
:- ['../../Env/env_man.pl'].
:- ['digger'].

server_port(_).
server_host('localhost').

% Run id, size, pit probability (%), golds, scenario.
wumpus_config(flux(digger), 4, 10, 1, random).

:- ['../../Env/dev_managers'].

load_device(virtual_wumpus, Command, Address) :-
    (   Address = [Host, Port] -> true ; Host = null, Port = null ),
    device_manager(virtual_wumpus, swi, Command, [Host, Port]).

how_to_execute(Action, virtual_wumpus, Action).
translateExogAction(Code, Code).

% For the tests: an exogenous event the agent ignores.
exog_action(ping).

main :-
    init,
    writeln('digger: starting'),
    ( dig -> writeln('digger: done') ; writeln('digger: gave up') ),
    fin.

% Each elementary action of digger.pl is one or more device actions; the
% percepts come back as true/false.
perform(enter, Percepts) :-
    device(enter, _),
    percepts(Percepts).
perform(forward, Percepts) :-
    device(moveFwd, _),
    percepts(Percepts).
perform(step, []) :-
    device(moveFwd, _).
perform(turn, []) :-
    device(turn, _).
perform(grab, []) :-
    device(pickGold, _).
perform(climb, []) :-
    device(climb, _).

percepts([Breeze, Stench, Glitter]) :-
    device(senseBreeze, B), truth(B, Breeze),
    device(smell, S), truth(S, Stench),
    device(senseGold, G), truth(G, Glitter).

truth(1, true).
truth(0, false).

% DIGGER_THINK=Seconds (for the tests): the agent thinks that long
% before each device action, so that events arrive while it does.
device(Action, Outcome) :-
    (   getenv('DIGGER_THINK', T), atom_number(T, Seconds) -> sleep(Seconds) ; true ),
    now(H),
    execute_action(Action, H, _, _, Outcome),
    Outcome \== failed,
    update_now([Action|H]).
