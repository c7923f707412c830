/*  plunit tests for prolog/em/exog_port.pl: every kind of line a person or
    a hostile script may type into the exogenous port gets a decision, and
    nothing read is ever called.
*/
:- use_module('../../../prolog/em/exog_port').
:- use_module(library(plunit)).

% A small domain, as a legacy main file would declare it in user.
:- dynamic user:exog_action/1, user:called/1.
user:exog_action(on(N)) :- integer(N).
user:exog_action(heat).
user:exog_action(msg(_)).
user:exog_action(cfg(_)).

% If anything read from the line were called, these would leave a mark.
user:boom :- assertz(user:called(boom)).
user:fly(me) :- assertz(user:called(fly)).

decided(Line, Kind, Text) :-
    exog_line(Line, Kind, Text).

error_reason(Line, Reason) :-
    exog_line(Line, error, Reason).

nested(Open, Close, Depth, Line) :-
    length(Opens, Depth), maplist(=(Open), Opens),
    length(Closes, Depth), maplist(=(Close), Closes),
    atomic_list_concat(Opens, Prefix),
    atomic_list_concat(Closes, Suffix),
    atomic_list_concat([Prefix, x, Suffix], Atom),
    atom_string(Atom, Line).

repeated(Piece, Times, Tail, Line) :-
    length(Pieces, Times), maplist(=(Piece), Pieces),
    atomic_list_concat(Pieces, Prefix),
    atomic_list_concat([Prefix, Tail], Atom),
    atom_string(Atom, Line).

:- begin_tests(exog_port_actions).

test(with_full_stop) :-
    decided("on(3).", action, "on(3)").
test(without_full_stop) :-
    decided("on(3)", action, "on(3)").
test(layout_around) :-
    decided("   on( 3 ) .  \r", action, "on(3)").
test(atom_action) :-
    decided("heat", action, "heat").
test(canonical_quoting) :-
    decided("msg('hello world')", action, "msg('hello world')").
test(trailing_comment) :-
    decided("on(7) % seen by the sensor", action, "on(7)").
test(strings_kept) :-
    decided("msg(\"x y\")", action, "msg(\"x y\")").
test(long_list_is_not_deep) :-
    numlist(1, 5000, Ns),
    format(string(Line), "msg(~w)", [Ns]),
    decided(Line, action, Text),
    string_concat("msg([1,2,3,", _, Text).
test(operators_of_user) :-
    decided("msg(a-b:c)", action, "msg(a-b:c)").

:- end_tests(exog_port_actions).

:- begin_tests(exog_port_system).

test(halt_is_a_request_not_a_goal) :-
    decided("halt.", system, "halt").
test(each_request, [forall(system_request(R))]) :-
    atom_string(R, S),
    decided(S, system, S),
    string_concat(S, ".", Dotted),
    decided(Dotted, system, S).
test(halt_with_argument_is_not_a_request) :-
    error_reason("halt(1)", Reason),
    sub_string(Reason, 0, _, _, "not an exogenous action").
test(abort_not_called) :-
    decided("abort.", system, "abort").

:- end_tests(exog_port_system).

:- begin_tests(exog_port_rejected).

test(unknown_action) :-
    error_reason("fly(me).", "not an exogenous action: fly(me)").
test(domain_guard_applies) :-
    error_reason("on(three)", "not an exogenous action: on(three)").
test(never_called, [true(Marks == [])]) :-
    error_reason("boom", _),
    error_reason("fly(me)", _),
    findall(M, user:called(M), Marks).
test(named_variable) :-
    error_reason("on(X)", "variables are not accepted: X").
test(two_variables) :-
    error_reason("msg(f(X, Y))", "variables are not accepted: X,Y").
test(anonymous_variable) :-
    error_reason("msg(_)", "variables are not accepted").
test(dict_with_variable_tag) :-
    error_reason("_{a:1}", "variables are not accepted").
test(unterminated_quote) :-
    error_reason("msg('abc", Reason),
    once(sub_string(Reason, _, _, _, "quoted")).
test(unterminated_double_quote) :-
    error_reason("msg(\"abc", Reason),
    sub_string(Reason, 0, _, _, "Syntax error").
test(unbalanced) :-
    error_reason("on(3", Reason),
    sub_string(Reason, 0, _, _, "Syntax error").
test(two_terms) :-
    error_reason("on(1). on(2).", "one term per line: text after the term").
test(double_full_stop) :-
    error_reason("on(1)..", Reason),
    sub_string(Reason, 0, _, _, "Syntax error").
test(empty) :-
    error_reason("", "empty line").
test(blank) :-
    error_reason(" \t ", "empty line").
test(binary_garbage) :-
    error_reason("\x00\\x01\\x7f\\xff\ \xfe\", Reason),
    \+ sub_string(Reason, _, _, _, "\n").
test(quasi_quotation_not_evaluated) :-
    error_reason("msg({|html||<b>x</b>|})", "quasi quotations are not accepted").
test(cyclic_looking_unification) :-
    error_reason("X = f(X)", "variables are not accepted: X").
test(cyclic_looking_substitution) :-
    error_reason("@(X, [X = f(X)])", "variables are not accepted: X").
test(deep_brackets_refused_before_reading) :-
    nested("f(", ")", 20000, Line),
    error_reason(Line, "term nested too deep (more than 256)").
test(deep_lists) :-
    nested("[", "]", 20000, Line),
    error_reason(Line, "term nested too deep (more than 256)").
test(deep_curly) :-
    nested("{", "}", 20000, Line),
    error_reason(Line, "term nested too deep (more than 256)").
test(deep_operator_chain) :-
    repeated("a:", 30000, "b", Chain),
    string_concat("msg(", Chain, Line0),
    string_concat(Line0, ")", Line),
    error_reason(Line, "term nested too deep (more than 256)").
test(deep_prefix_operators) :-
    repeated("- ", 30000, "a", Line),
    error_reason(Line, "term nested too deep (more than 256)").
test(moderate_nesting_accepted) :-
    nested("f(", ")", 100, Inner),
    format(string(Line), "msg(~w)", [Inner]),
    decided(Line, action, _).
test(too_long) :-
    length(Codes, 70000), maplist(=(0'a), Codes),
    string_codes(Line, Codes),
    error_reason(Line, Reason),
    sub_string(Reason, 0, _, _, "line too long").
test(limits_are_options) :-
    exog_line("msg(f(g(h)))", error, _, [max_depth(2)]),
    exog_line("msg(abcdef)", error, _, [max_length(5)]),
    exog_line("msg(abcdef)", action, _, [max_length(20), max_depth(2)]).
test(reply_is_one_line, [forall(member(L, ["'a\nb", "f(a", "\"", "0'", "1e"]))]) :-
    exog_line(L, _, Text),
    \+ sub_string(Text, _, _, _, "\n").

test(comment_only) :-
    error_reason("% nothing here", _).
test(open_comment) :-
    error_reason("/* never closed", Reason),
    sub_string(Reason, 0, _, _, "Syntax error").
test(random_text_always_decided, [forall(between(1, 300, Seed))]) :-
    set_random(seed(Seed)),
    random_between(1, 200, Length),
    length(Codes, Length),
    maplist(random_code, Codes),
    string_codes(Line, Codes),
    exog_line(Line, Kind, Text),
    memberchk(Kind, [action, system, error]),
    \+ sub_string(Text, _, _, _, "\n").

:- end_tests(exog_port_rejected).

% Printable ASCII, layout and the characters the reader cares about most.
random_code(Code) :-
    random_member(Code, `abcXY_019 ().,;:[]{}|'"\\%/*+-=<>!@#$^&~\t`).

% SWI-Prolog never frees a functor: names never seen before come out of a
% budget for the run, spent only by what the reader really made.
:- begin_tests(exog_port_functor_budget, [setup(flag(exog_port_new_functors, _, 0))]).

test(functors_of_a_line, [true(F == [(+)/3, f/4, g/2, 'quoted name'/0])]) :-
    line_functors("f(a, g(b, c), [1,2], 'x(y)'), 'quoted name'(), +(1,2,3)", F0),
    msort(F0, F).
test(strings_and_operators_make_none, [true(F == [])]) :-
    line_functors("\"s(x)\" :- 0'( , a - b", F).
test(budget_spent_then_refused) :-
    flag(exog_port_new_functors, _, 0),
    exog_line("qq_never_seen_1(a)", error, T1, [max_new_functors(2)]),
    assertion(sub_string(T1, 0, _, _, "not an exogenous action")),
    exog_line("qq_never_seen_2(a)", error, _, [max_new_functors(2)]),
    exog_line("qq_never_seen_3(a)", error, T3, [max_new_functors(2)]),
    assertion(sub_string(T3, _, _, _, "budget")),
    assertion(\+ current_functor(qq_never_seen_3, 1)),
    % known names cost nothing and are still served
    exog_line("on(3)", action, "on(3)", [max_new_functors(2)]),
    exog_line("qq_never_seen_1(b)", error, T4, [max_new_functors(2)]),
    assertion(sub_string(T4, 0, _, _, "not an exogenous action")).
test(a_line_that_does_not_read_spends_nothing) :-
    flag(exog_port_new_functors, _, 0),
    exog_line("Qq_var_name(a", error, _, [max_new_functors(5)]),
    flag(exog_port_new_functors, Spent, Spent),
    assertion(Spent == 0).

:- end_tests(exog_port_functor_budget).

% plain_line_kind/2: the decision for a line the C++ side read itself.
:- begin_tests(exog_port_plain_lines).

test(action) :-
    plain_line_kind(on(3), action).
test(request) :-
    plain_line_kind(halt, system).
test(not_an_action, [fail]) :-
    plain_line_kind(on(x), _).
test(operator_functor_is_left_to_the_full_check, [fail]) :-
    plain_line_kind(msg(dynamic(a)), _).
test(operator_atom_is_plain) :-
    plain_line_kind(msg(dynamic), action).
test(same_as_exog_line, [forall(member(T, [on(3), heat, msg(f(a,b)), halt, status, cfg(x)]))]) :-
    plain_line_kind(T, Kind),
    format(string(Line), "~q", [T]),
    exog_line(Line, Kind, Text),
    format(string(Text), "~q", [T]).

:- end_tests(exog_port_plain_lines).
