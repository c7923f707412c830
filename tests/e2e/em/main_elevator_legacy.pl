% A main file of the 2002-2015 kind for the elevator domain, reduced to its
% execution information: the building is the indigolog-elevator device,
% started by a legacy load_device/3 shell command; every action runs there.
% (The e2e scripts give the device's executable and settings in ELEVATOR_CMD.)
:- consult('../../../domains/elevator/elevator').

load_device(elevator, Command, [Host, Port]) :-
    getenv('ELEVATOR_CMD', Base),
    atomic_list_concat([Base, ' host=', Host, ' port=', Port], Command).

how_to_execute(Action, elevator, Action).
