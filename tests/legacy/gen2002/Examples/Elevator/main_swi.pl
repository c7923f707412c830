/*  Main file of the elevator application, laid out as the 2002-2015
    distribution wanted it (Examples/Elevator/main_swi.pl): it loads the
    system by relative path, the domain, and states how actions run on
    the standard simulator device.

    Written for indigologd's tests; the system files it names do not exist
    in this tree: indigologd resolves them to its own components.
*/

:- include('../../lib/systemvar').
:- ['../../Interpreters/indigolog'].
:- consult(['../../Env/env_man.pl']).
:- consult('../../Eval/evalbat').
:- ['../../Env/dev_managers'].
:- consult(elevator).

% The environment manager's address: any free port on this machine.
server_port(_).
server_host(localhost).

% The only device: the simulator, started with the EM address.
load_device(Env, Command, Address) :-
    member((Env, Type), [(simulator, swi)]),
    (   var(Address)
    ->  Host = null, Port = null
    ;   Address = [Host, Port]
    ),
    device_manager(Env, Type, Command, [Host, Port]).

% Every action goes to the simulator; the call buttons are read by number.
how_to_execute(look(N), simulator, read_button(N)) :- !.
how_to_execute(Action, simulator, Action).

% The simulator reports a call on floor N as call(N); its button readings
% are 1 (lit) and 0.
translateExogAction(call(N), on(N)) :- !.
translateExogAction(CodeAction, Action) :- actionNum(Action, CodeAction).

translateSensing(look(_), 1, on) :- !.
translateSensing(look(_), 0, off) :- !.
translateSensing(_, SensorValue, SensorValue).

actionNum(X, X).

% Asks which controller to run and runs it.
main :-
    findall(C, proc(mainControl(C), _), Controllers),
    repeat,
    format("Controllers available: ~w~nWhich one? ", [Controllers]),
    read(C),
    member(C, Controllers),
    !,
    indigolog(mainControl(C)).

:- set_option(debug_level, 1).
:- set_option(wait_step, 0).
:- set_option(type_em, thread).
