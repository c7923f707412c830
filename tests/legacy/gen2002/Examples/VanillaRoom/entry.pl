/*  The vanilla room's entry points, shared by main_swi.pl and main_ecl.pl:
    main/0 asks which controller to run, as the 2002-2015 Elevator-Vanilla
    main2 did; night/0 is an entry point of its own that sets a fact first,
    as CLIMA's golog1 ... boss did. Written for indigologd's tests.
*/
:- dynamic late/0.

main :- write('Which controller do you want to run: calm or busy? '),
    read(S), nl,
    write('Executing controller: *'), write(S), writeln('*'),
    (   S = calm -> indigolog(calm_control)
    ;   S = busy -> indigolog(busy_control)
    ;   writeln('Sorry, you have to select one of the two controllers')
    ).

night :- assert(late), indigolog(calm_control).
