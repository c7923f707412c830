% The library legacy applications call unqualified, in module user.
:- use_module('../../../prolog/indigologd').

:- begin_tests(legacy_tools).

test(concat_atom) :-
    user:concat_atom([a, 1, "b"], A), A == a1b,
    user:concat_atom([x, y], '-', B), B == 'x-y',
    user:concat_atom(Parts, '/', 'p/q/r'), Parts == [p, q, r].

test(subv) :-
    user:subv(n, 3, [serve(n), f(g(n), m)], T),
    T == [serve(3), f(g(3), m)].

test(get_integer_in_order) :-
    findall(N, user:get_integer(2, N, 5), Ns),
    Ns == [2, 3, 4, 5].

test(get_integer_empty, [fail]) :-
    user:get_integer(3, _, 2).

test(shuffle_is_permutation) :-
    numlist(1, 20, L),
    user:shuffle(L, S),
    msort(S, Sorted),
    Sorted == L.

test(any_to_string) :-
    user:any_to_string(abc, S1), S1 == "abc",
    user:any_to_string(f(x, 1), S2), S2 == "f(x,1)",
    user:any_to_string("s", S3), S3 == "s",
    user:any_to_string(42, S4), S4 == "42".

test(string_to_number) :-
    user:string_to_number("42", N1), N1 == 42,
    user:string_to_number('3.5', N2), N2 == 3.5,
    user:string_to_number(`7`, N3), N3 == 7.

test(string_to_number_not_a_number, [fail]) :-
    user:string_to_number("forty", _).

test(set_option_debug_level, [cleanup(user:set_option(debug_level, 0))]) :-
    user:set_option(debug_level, 3),
    user:get_option(debug_level, L), L == 3,
    user:set_option('type_EM', thread),
    user:get_option(type_em, T), T == thread,
    user:set_option(wait_step = 2),
    user:get_option(wait_step, W), W == 2.

test(report_message_respects_debug_level, [cleanup(user:set_option(debug_level, 0))]) :-
    user:set_option(debug_level, 1),
    with_output_to(string(Out),
                   with_error_to_current(( user:report_message(system(2), hidden),
                                           user:report_message(system(1), ['shown ', 1]),
                                           user:report_message(program, "always") ))),
    Out == "SYSTEM(1): shown 1\nPROGRAM: always\n".

test(logging) :-
    with_output_to(string(Out),
                   with_error_to_current(user:logging(info, "floor ~w", [3]))),
    Out == "INFO: floor 3\n".

test(logging_levels, [cleanup(user:set_option(log_level, 1))]) :-
    with_output_to(string(Out),
                   with_error_to_current(( user:logging(info(5, app), "hidden ~w", [x]),
                                           user:logging(system(1, em), "shown"),
                                           user:set_option(log_level, 5),
                                           user:logging(info(5, app), "now ~w", [shown]) ))),
    Out == "SYSTEM[1,em]: shown\nINFO[5,app]: now shown\n".

test(replace_element) :-
    user:replace_element([a, b, a], a, c, L),
    L == [c, b, c].

test(catch_succ_and_fail) :-
    with_output_to(string(_), with_error_to_current(user:catch_succ(atom_length(_, _), 'oops'))),
    \+ with_output_to(string(_), with_error_to_current(user:catch_fail(atom_length(_, _), 'oops'))),
    user:catch_fail(true, 'never').
test(catch_passes_the_interrupt_on) :-
    catch(user:catch_succ(throw(indigologd_interrupt(3)), 'oops'), E1, true),
    assertion(E1 == indigologd_interrupt(3)),
    catch(user:catch_fail(throw(indigologd_interrupt(4)), 'oops'), E2, true),
    assertion(E2 == indigologd_interrupt(4)).

test(sleep_builtin) :-
    user:sleep(0).

test(type_prolog) :-
    user:type_prolog(T), T == swi.

test(sensing_action, [ setup(( assertz(user:prim_action(look)), assertz(user:senses(look, lit)) )),
                       cleanup(( retractall(user:prim_action(look)), retractall(user:senses(look, lit)) )) ]) :-
    user:sensing_action(look, _),
    \+ user:sensing_action(walk, _).

:- end_tests(legacy_tools).

%   Goal runs with user_error sent to the current output.
with_error_to_current(Goal) :-
    stream_property(Err, alias(user_error)),
    current_output(Out),
    setup_call_cleanup(set_stream(Out, alias(user_error)),
                       Goal,
                       set_stream(Err, alias(user_error))).
