:- use_module(library(plunit)).
:- use_module('../../../prolog/indigologd').
:- use_module('../../../prolog/check/check').
:- use_module('../../../prolog/check/sensing_script').
:- ensure_loaded(mistakes_domain).

with_script(Text, Goal) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S),
    call_cleanup(call(Goal, File), delete_file(File)).

script_pairs(Text, Pairs) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S),
    call_cleanup(read_sensing_script(File, Pairs), delete_file(File)).

read_script(File, Pairs) :-
    read_sensing_script(File, Pairs).

script_error(Text, Line, Why) :-
    catch(( with_script(Text, [F]>>read_script(F, _)), fail ),
          sensing_script(_:Line, Why), true).

:- begin_tests(sensing_script).

test(plain, [true(A-O == look(3)-on)]) :- script_line("look(3) on", A, O).
test(compound_with_blanks, [true(O == f(x, y))]) :- script_line("scan f(x, y)", _, O).
test(quoted, [true(O == 'very low')]) :- script_line("check 'very low'", _, O).
test(list, [true(O == [1, 2])]) :- script_line("count [1, 2]", _, O).
test(action_with_blanks, [true(A-O == go(a, b)-g(1, 2))]) :- script_line("go(a, b) g(1, 2)", A, O).
test(extra_words, [fail]) :- script_line("look(3) on off", _, _).
test(one_word, [fail]) :- script_line("look(3)", _, _).

test(pairs_with_lines, [true(P == [pair(2, "check_pot", "'very low'"), pair(4, "check_pot", "[1,2]")])]) :-
    script_pairs("% comment\ncheck_pot 'very low'\n\ncheck_pot [1, 2]\n", P).
test(not_sensing, [true(L == 2)]) :-
    script_error("check_pot full\npick on\n", L, Why),
    assertion(sub_string(Why, _, _, _, "pick is not a sensing action")).
test(extra_words_error, [true(L == 1)]) :-
    script_error("check_pot full now\n", L, Why),
    assertion(sub_string(Why, _, _, _, "extra words")).
test(unreadable, [true(L == 1)]) :-
    script_error("check_pot f(x,\n", L, _).
test(message_names_file_line) :-
    message_to_codes(sensing_script('s.txt':3, "why"), Codes),
    string_codes(S, Codes),
    split_string(S, "", "\n", [Text]),
    assertion(Text == "s.txt:3: why").

message_to_codes(Msg, Codes) :-
    '$messages':translate_message(Msg, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

:- end_tests(sensing_script).
