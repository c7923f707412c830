/*  The elevator of ../Elevator with an older main file, as the manual
    wrote them: no dev_managers, load_environment/3 (the older name of
    load_device/3) starting the simulator device manager by its own
    command in a terminal window (xterm). Written for indigologd's tests.
*/

:- ['../../lib/systemvar'].
:- ['../../Interpreters/indigolog'].
:- ['../../Env/env_man'].
:- ['../../Eval/evalbat'].
:- ['../Elevator/elevator'].

server_port(_).
server_host('127.0.0.1').

load_environment(simulator, Command, [Host, Port]) :-
    concat_atom(['xterm -e pl host=', Host, ' port=', Port,
                 ' debug=1 -b ../../Env/env_sim.pl -e start'], Command).

how_to_execute(Action, simulator, Action).

translateExogAction(CodeAction, CodeAction).
translateSensing(_, SensorValue, SensorValue).

:- set_option(debug_level, 0).
