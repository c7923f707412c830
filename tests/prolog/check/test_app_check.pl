:- use_module(library(plunit)).
:- use_module('../../../prolog/indigologd').
:- use_module('../../../prolog/check/check').
:- use_module('../../../prolog/check/app_check').
:- ensure_loaded(mistakes_domain).

lines(Lines) :-
    check_application(Fs),
    finding_lines(Fs, Lines).

finding(Part) :-
    lines(Lines),
    member(L, Lines),
    sub_string(L, _, _, _, Part),
    !.

:- begin_tests(app_check).

test(typo_with_line) :-
    assertion(finding("mistakes_domain.pl:34: in proc typo/0: giv(ann) is neither an action")).
test(typo_suggestion) :-
    assertion(finding("did you mean give/1?")).
test(missing_poss) :-
    assertion(finding("action brew has no precondition: no poss/2 clause for brew/0")).
test(missing_prim_action) :-
    % grind is not used by any proc; its poss/2 alone is no finding
    assertion(\+ finding("grind is not declared")).
test(pos_for_poss) :-
    assertion(finding("pos/2 is not read by indigologd: did you mean poss/2?")),
    assertion(finding("no poss/2 clause for pour/0 (pos/2 is defined")).
test(undefined_fluent) :-
    assertion(finding("delivered(ann) is not declared as a fluent")).
test(no_initial_value) :-
    assertion(finding("fluent pot has no initial value")).
test(exogenous_executed) :-
    assertion(finding("request(ann) is an exogenous action but no primitive action")).
test(bound_names_are_no_fluents) :-
    assertion(\+ finding("bound_names")).
test(clean_parts_no_findings) :-
    assertion(\+ finding("proc deliver/1")),
    assertion(\+ finding("fluent loc")).
test(controllers, [true(Cs-Open == [one, 2]-false)]) :-
    controllers(Cs, Open).
test(controller_offered) :-
    assertion(controller_offered("one")),
    assertion(controller_offered("2")),
    assertion(\+ controller_offered("three")).

:- end_tests(app_check).
