% SWI-Prolog's library index kept by a saved state (prolog/daemon/
% library_index.pl): captured, put back only when $autoload has none and
% the index files are the captured ones, and autoloading works from it.
:- use_module(library(plunit)).
:- use_module('../../../prolog/daemon/library_index').

:- begin_tests(library_index, [cleanup(reset)]).

% $autoload as a start from a saved state finds it: no index at all.
forget_swi_index :-
    retractall('$autoload':library_index(_, _, _)),
    retractall('$autoload':autoload_directories(_)),
    retractall('$autoload':index_checked_at(_)).

reset :-
    forget_swi_index,
    retractall(library_index:restored).

index_size(N) :-
    predicate_property('$autoload':library_index(_, _, _), number_of_clauses(N)).

test(captured, [true(N > 1000)]) :-
    capture_library_index,
    aggregate_all(count, library_index:saved_index(_, _, _), N),
    once(library_index:saved_directories([_|_])).

test(put_back, [true(N1 == N0)]) :-
    capture_library_index,
    index_size(N0),
    reset,
    \+ '$autoload':autoload_directories(_),
    restore_library_index,
    library_index_restored,
    index_size(N1),
    '$autoload':autoload_directories(_).

% An autoload from the restored index: a predicate of a library this test
% never loaded, found through the index and loaded.
test(autoloads_from_it, [true(Sum == 6)]) :-
    capture_library_index,
    reset,
    restore_library_index,
    '$autoload':library_index(sum_list(_, _), lists, _),
    '$find_library'(user, sum_list, 2, lists, _),
    lists:sum_list([1, 2, 3], Sum).

test(not_over_swis_own) :-
    capture_library_index,
    retractall(library_index:restored),
    '$autoload':autoload_directories(_),
    restore_library_index,
    \+ library_index_restored.

% SWI-Prolog's library changed after the capture (a size or a time that is
% not the captured one): left to SWI, which reads its index itself.
test(index_file_changed) :-
    capture_library_index,
    once(library_index:saved_stamp(File, Size, Modified)),
    retract(library_index:saved_stamp(File, Size, Modified)),
    Other is Modified - 1,
    assertz(library_index:saved_stamp(File, Size, Other)),
    reset,
    restore_library_index,
    \+ library_index_restored,
    \+ '$autoload':autoload_directories(_).

:- end_tests(library_index).
