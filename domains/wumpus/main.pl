/*  Main file of the Wumpus example (legacy generation): the agent of
    wumpus.pl against the Wumpus world device indigolog-wumpus.

        build/indigologd domains/wumpus/main.pl

    (the file selects the possible-values projector itself, as a legacy
    main file does by loading eval_know; --projector know says the same).
    The world is the one wumpus_config/5 states: RunId, Size, PPits (pit
    probability, percent), NoGolds, Scenario: `random` (a new world every
    run), seed(N) (the same world for the same N) or world(File) (a fixed
    world file, see devices/wumpus/wumpus_world.hpp). Another world
    without editing this file:

        build/indigologd domains/wumpus/main.pl \
            --device 'wumpus=build/indigolog-wumpus seed=7'

    The device executable is $INDIGOLOG_WUMPUS, else build/indigolog-wumpus
    of this checkout, else indigolog-wumpus on the PATH.
*/

:- dynamic wumpus_main_dir/1.
:- prolog_load_context(directory, Dir), retractall(wumpus_main_dir(_)), assertz(wumpus_main_dir(Dir)).

:- consult(wumpus).

% The possible-values projector (when run by indigologd).
:- (   current_predicate(projector:set_projector/1)
   ->  projector:set_projector(know)
   ;   true
   ).

wumpus_config(indigolog(default), 8, 10, 1, random).

% The risk-aware controller unless --controller says otherwise.
default_controller(2).

load_device(wumpus, Command, [Host, Port]) :-
    wumpus_device_executable(Exe),
    wumpus_config(_, Size, PPits, NoGolds, Scenario),
    scenario_argument(Scenario, World),
    format(atom(Command), '~w host=~w port=~w size=~w ppits=~w nogolds=~w ~w',
           [Exe, Host, Port, Size, PPits, NoGolds, World]).

scenario_argument(random, World) :-
    !,
    random_between(1, 1000000, Seed),
    format(atom(World), 'seed=~w', [Seed]).
scenario_argument(seed(N), World) :-
    !,
    format(atom(World), 'seed=~w', [N]).
scenario_argument(world(File), World) :-
    format(atom(World), 'world=~w', [File]).

wumpus_device_executable(Exe) :-
    getenv('INDIGOLOG_WUMPUS', Exe),
    !.
wumpus_device_executable(Exe) :-
    wumpus_main_dir(Dir),
    atomic_list_concat([Dir, '/../../build/indigolog-wumpus'], Exe0),
    exists_file(Exe0),
    !,
    absolute_file_name(Exe0, Exe).
wumpus_device_executable('indigolog-wumpus').

how_to_execute(A, wumpus, D) :-
    wumpus_device_action(A, D).
