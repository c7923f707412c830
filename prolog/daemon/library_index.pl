:- module(library_index,
          [ capture_library_index/0,
            restore_library_index/0,
            library_index_restored/0
          ]).
/** <module> SWI-Prolog's autoload index, kept in the saved state

The first call of a run to a library predicate not imported (an
application's unqualified delete/3 or member/2) makes SWI-Prolog read its
library index, INDEX.pl: about 10 ms, paid by the first step that calls
one, often the first action's. A saved state does not keep that index
(it is data of the system module `$autoload`), so the build captures it
(capture_library_index/0, while the state is saved) and each start from
the state puts it back (restore_library_index/0, ~1.3 ms).

The index is put back only while each index file is the one captured
(same size and modification time): after SWI-Prolog's library changed,
SWI reads its index itself, as without this module. Nothing is done when
`$autoload` does not keep its index as SWI-Prolog 9 does.
*/

:- use_module(library(lists), [member/2]).

:- dynamic saved_index/3,        % Head, Module, File
           saved_directories/1,  % IndexFiles
           saved_stamp/3,        % IndexFile, Size, Modified
           restored/0.

%!  capture_library_index is det.
%
%   Reads SWI-Prolog's library index (if not read yet) and keeps a copy
%   of it, with the size and time of each index file, in this module's
%   own clauses, which a saved state keeps.
capture_library_index :-
    retractall(saved_index(_, _, _)),
    retractall(saved_directories(_)),
    retractall(saved_stamp(_, _, _)),
    (   index_kept_as_expected,
        catch('$autoload':'$find_library'(user, delete, 3, _, _), _, fail),
        '$autoload':autoload_directories(Files)
    ->  forall('$autoload':library_index(Head, Module, File),
               assertz(saved_index(Head, Module, File))),
        assertz(saved_directories(Files)),
        forall(member(Index, Files),
               (   stamp(Index, Size, Modified)
               ->  assertz(saved_stamp(Index, Size, Modified))
               ;   true
               ))
    ;   true
    ).

%!  restore_library_index is det.
%
%   Puts the captured index back into `$autoload`, unless SWI-Prolog has
%   an index already, nothing was captured, or an index file is no longer
%   the one captured.
restore_library_index :-
    (   index_kept_as_expected,
        \+ '$autoload':autoload_directories(_),
        saved_directories(Files),
        forall(member(Index, Files),
               ( saved_stamp(Index, Size, Modified),
                 stamp(Index, Size, Modified)
               ))
    ->  with_mutex('$autoload', put_back(Files))
    ;   true
    ).

put_back(Files) :-
    retractall('$autoload':library_index(_, _, _)),
    forall(saved_index(Head, Module, File),
           assertz('$autoload':library_index(Head, Module, File))),
    assertz('$autoload':autoload_directories(Files)),
    retractall('$autoload':index_checked_at(_)),
    get_time(Now),
    assertz('$autoload':index_checked_at(Now)),
    retractall(restored),
    assertz(restored).

%!  library_index_restored is semidet.
%
%   True when this start put the captured index back.
library_index_restored :-
    restored.

% SWI-Prolog 9 keeps its index in these three dynamic predicates.
index_kept_as_expected :-
    forall(member(PI, [library_index/3, autoload_directories/1, index_checked_at/1]),
           ( PI = Name/Arity,
             functor(Head, Name, Arity),
             predicate_property('$autoload':Head, dynamic)
           )).

stamp(File, Size, Modified) :-
    exists_file(File),
    size_file(File, Size),
    time_file(File, Modified).

% When the state starts, before any step runs. (Put back lazily, from the
% user:exception/3 hook at the first undefined predicate, it was inside a
% step: an event's interrupt thrown while the hook ran turned into an
% "Unknown procedure" fault of the run.)
:- initialization(restore_library_index, restore).
