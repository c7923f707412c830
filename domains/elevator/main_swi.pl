% The elevator application as its users laid it out: a main file of the
% 2002-2015 kind that loads the domain and runs every action on the
% building simulator, the standard `elevator` device (indigolog-elevator).
%
%   build/indigologd domains/elevator/main_swi.pl --controller 4
%
% The building matches the domain's initial state (floors 1..6, the car at
% floor 3) but its call buttons are its own: floors 2 and 4 are lit, so a
% controller that senses them with look(N) serves 2 and 4, not the 2 and 5
% the domain assumes.
:- consult(elevator).

load_device(elevator, Command, [Host, Port]) :-
    device_manager(elevator, swi, Base, [Host, Port]),
    atom_concat(Base, ' floors=6 lowest=1 start=3 lit=2,4', Command).

how_to_execute(Action, elevator, Action).

translateExogAction(Code, Code).
