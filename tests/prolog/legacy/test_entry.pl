% Entry points of a 2024-25 main file: dir/2 loads, main/0 and
% initialization(main) never run, controls by --controller, and the
% 2024-25 system exogenous actions act as their 2002-2015 twins.
:- use_module('../../../prolog/indigologd').
:- use_module(library(filesex)).

:- dynamic loaded/0.

load_main :-
    loaded,
    !.
load_main :-
    tmp_file(gen2024, Dir),
    directory_file_path(Dir, 'examples/app', App),
    make_directory_path(App),
    directory_file_path(App, 'main.pl', Main),
    directory_file_path(App, 'app.pl', Domain),
    write_file(Main, "
:- dir(indigolog, F), consult(F).
:- dir(eval_bat, F), consult(F).
:- [app].
main :- read(C), indigolog(control(C)).
:- initialization(main).
"),
    write_file(Domain, "
fun_fluent(n).
initially(n, 0).
prim_action(tick).
poss(tick, n < 2).
causes_val(tick, n, V, V is n + 1).
exog_action(bell).
proc(control(count), while(n < 2, tick)).
proc(control(react), prioritized_interrupts([interrupt(n < 2, tick), interrupt(true, wait)])).
"),
    indigologd:load_application([Main], Errors),
    assertion(Errors == []),
    assertz(loaded).

write_file(File, Text) :-
    setup_call_cleanup(open(File, write, S), write(S, Text), close(S)).

:- begin_tests(legacy_entry, [setup(load_main)]).

test(control_by_name) :-
    indigologd:main_program(count, '', E),
    assertion(E == while(n < 2, tick)).

test(no_program_without_controller, [error(existence_error(procedure, _))]) :-
    with_output_to(string(_),
                   ( stream_property(Err, alias(user_error)),
                     current_output(Out),
                     setup_call_cleanup(set_stream(Out, alias(user_error)),
                                        indigologd:main_program('', '', _),
                                        set_stream(Err, alias(user_error))) )).

test(system_exogenous_declared_once) :-
    findall(A, user:exog_action(A), As),
    msort(As, Sorted),
    assertion(Sorted =@= [abort, bell, break_indi, debug, debug_indi, end_indi, halt, halt_indi,
                          pause, reset, wait_exog, wait_indi(_)]).

test(halt_indi_halts) :-
    projector:initializeDB,
    indigologd:main_program(react, '', E),
    transfinal:trans(E, [halt_indi], _, H),
    assertion(H == [halt_exec, halt_indi]).

test(end_indi_halts) :-
    projector:initializeDB,
    indigologd:main_program(react, '', E),
    transfinal:trans(E, [end_indi], _, H),
    assertion(H == [halt_exec, end_indi]).

test(break_indi_pauses) :-
    projector:initializeDB,
    indigologd:main_program(react, '', E),
    transfinal:trans(E, [break_indi], _, H),
    assertion(H == [break_exec, break_indi]).

test(debug_indi_then_dropped) :-
    projector:initializeDB,
    indigologd:main_program(react, '', E),
    transfinal:trans(E, [debug_indi], _, H),
    assertion(H == [debug_exec, debug_indi]),
    indigologd:history_without([debug_indi, bell, debug], debug, H1),
    assertion(H1 == [bell]),
    indigologd:history_without([break_indi, bell], pause, H2),
    assertion(H2 == [bell]).

test(program_runs_without_requests) :-
    projector:initializeDB,
    indigologd:main_program(react, '', E),
    transfinal:trans(E, [], _, H),
    assertion(H == [tick]).

:- end_tests(legacy_entry).

% --controller and a main/0 that reads: run only when no program is named
% for the answer by the conventions; what it records is the program.
:- begin_tests(choose_controller, [setup(load_main)]).

test(convention_first, [true(Ran == false)]) :-
    legacy_entry:choose_controller(count),
    ( legacy_entry:entry_ran(_) -> Ran = true ; Ran = false ).
test(main_reads_the_answer, [true(E == control(other))]) :-
    legacy_entry:choose_controller(other),
    legacy_entry:entry_ran(other),
    indigologd:main_program(other, '', E).
test(unreadable_answer_ignored, [true(Ran == false)]) :-
    legacy_entry:choose_controller('not a term ('),
    ( legacy_entry:entry_ran(_) -> Ran = true ; Ran = false ).

:- end_tests(choose_controller).

:- begin_tests(wait_step).

test(unset, [true(S =:= 0)]) :-
    legacy_tools:set_option(wait_step, 0),
    legacy_entry:wait_step(S).
test(seconds, [true(S == 2.0)]) :-
    legacy_tools:set_option(wait_step, 2),
    legacy_entry:wait_step(S),
    legacy_tools:set_option(wait_step, 0).
test(not_a_number, [true(S =:= 0)]) :-
    legacy_tools:set_option(wait_step, soon),
    legacy_entry:wait_step(S),
    legacy_tools:set_option(wait_step, 0).

% The cycle reads the pause from this flag.
test(flag_for_the_cycle, [true(V-W == 2.0-0.0)]) :-
    legacy_tools:set_option(wait_step, 2),
    current_prolog_flag(indigologd_wait_step, V),
    legacy_tools:set_option(wait_step, soon),
    current_prolog_flag(indigologd_wait_step, W),
    legacy_tools:set_option(wait_step, 0).

:- end_tests(wait_step).
