/*  A 2002-2015 main file (written for indigologd's tests) whose device is
    its own Prolog device manager, ../../Env/env_beacon.pl, started the way
    Env/dev_managers.pl started managers on SWI-Prolog (in a terminal).
    The domain is indigologd's elevator (floors 1..6, lit 2 and 5),
    controller 4: look at every call button, serve the lit ones, park.
*/
:- include('../../lib/systemvar').
:- consult('../../Interpreters/indigolog').
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/evalbat').
:- ['../../Env/dev_managers'].
:- consult('../../../../../../domains/elevator/elevator').

server_host(localhost).
server_port(_).

load_device(beacon, Command, [Host, Port]) :-
        concat_atom(['xterm -e "swipl -t start -f ../../Env/env_beacon.pl host=', Host,
                     ' port=', Port, ' mode=strict debug=1"'], Command).

how_to_execute(Action, beacon, Action).
translateExogAction(CodeAction, CodeAction).
translateSensing(_, SensorValue, SensorValue).
