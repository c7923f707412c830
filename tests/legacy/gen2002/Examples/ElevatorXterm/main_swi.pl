/*  The elevator of ../Elevator with an older main file: no
    dev_managers, the simulator device manager started by its own command
    in a terminal window (xterm), ECLiPSe-era options. Written for
    indigologd's tests.
*/

:- ['../../lib/systemvar'].
:- ['../../Interpreters/indigolog'].
:- ['../../Env/env_man'].
:- ['../../Eval/evalbat'].
:- ['../Elevator/elevator'].

server_port(_).
server_host('127.0.0.1').

load_device(simulator, Command, [Host, Port]) :-
    concat_atom(['xterm -e pl host=', Host, ' port=', Port,
                 ' debug=1 -b ../../Env/env_sim.pl -e start'], Command).

how_to_execute(Action, simulator, Action).

translateExogAction(CodeAction, CodeAction).
translateSensing(_, SensorValue, SensorValue).

:- set_option(debug_level, 0).
