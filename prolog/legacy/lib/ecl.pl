:- module(legacy_ecl,
          [ lib/1,                    % +Library
            (::)/2,                   % +Vars, +Domain
            chr2pl/1                  % +File
          ]).
/** <module> What ECLiPSe main files of the legacy system call

The 2015 Wumpus-FLUX main file was written for ECLiPSe 5.10 (there is no
ECLiPSe on Debian). What it asks of ECLiPSe before it loads the FLUX
interpreter is given here, in `user`:

  - `:- set_flag(Flag, Value)`: ECLiPSe's compiler and debugger settings
    (`debug_compile`, `variable_names`): accepted and ignored (the loader
    turns the directive into a call of set_flag/2 here: SWI-Prolog's own
    set_flag/2, a flag counter every module uses, is not replaced);
  - lib(Name): `fd` loads SWI-Prolog's library(clpfd) into `user` (the
    arithmetic constraints `#=`, `#\=`, `#<`, ..., reified with `#/\`,
    `#\/`) and declares `::` (op 700 xfx); `chr` loads library(chr);
    `scattered` (clauses of a predicate spread over a file), `fd_search`,
    `lists` need nothing more;
  - Vars :: Domain: Vars (a variable or a list of them) range over Domain,
    `A..B`, `[A..B]` or a list of integers and ranges;
  - chr2pl(File): ECLiPSe's CHR compiler; the FLUX constraints are our
    own kernel (lib/flux.pl), so nothing to compile.

library(tools_ecl), the system's ECLiPSe tools, is our lib/tools.pl
(loader.pl).
*/

:- use_module(library(apply)).
:- op(700, xfx, ::).
:- op(450, xfx, ..).          % as library(clpfd) has it

% library(clpfd) is loaded when an application asks for it (lib(fd), a
% domain declaration), never before: loading it changes how other
% applications' files compile (yall lambdas in domains/wumpus are no
% longer expanded at compile time).
:- use_module(library(lists)).

:- public set_flag/2.

%!  set_flag(+Flag, +Value) is det.
%
%   ECLiPSe's set_flag/2 as a directive of a main file: nothing in
%   SWI-Prolog needs these settings.
set_flag(Flag, Value) :-
    debug(legacy(ecl), "ECLiPSe set_flag(~q, ~q) ignored", [Flag, Value]).

%!  lib(+Library) is det.
%
%   ECLiPSe's lib/1 for the libraries legacy main files load.
lib(Name) :-
    must_be(atom, Name),
    (   ecl_library(Name, Action)
    ->  call(Action)
    ;   print_message(warning, format("legacy: ECLiPSe library ~q is not available; ignored", [Name]))
    ).

ecl_library(fd,        load_fd).
ecl_library(ic,        load_fd).
ecl_library(fd_search, true).
ecl_library(fd_global, load_fd).
ecl_library(scattered, true).
ecl_library(lists,     user:use_module(library(lists))).
ecl_library(chr,       user:use_module(library(chr))).

clpfd_loaded :-
    (   current_module(clpfd)
    ->  true
    ;   use_module(library(clpfd), [])
    ).

load_fd :-
    user:use_module(library(clpfd)),
    op(700, xfx, user:(::)).

%!  ::(+Vars, +Domain) is semidet.
%
%   ECLiPSe's domain declaration: each of Vars (a variable, an integer or
%   a list of them) is in Domain.
Vars :: Domain :-
    clpfd_loaded,
    domain_set(Domain, Set),
    (   is_list(Vars)
    ->  clpfd:ins(Vars, Set)
    ;   clpfd:in(Vars, Set)
    ).

domain_set(Domain, _) :-
    var(Domain),
    !,
    instantiation_error(Domain).
domain_set(A..B, A..B) :- !.
domain_set([D|Ds], Set) :-
    !,
    maplist(domain_part, [D|Ds], [P|Ps]),
    foldl(union_part, Ps, P, Set).
domain_set(N, N..N) :-
    integer(N),
    !.
domain_set(Domain, _) :-
    type_error(domain, Domain).

domain_part(A..B, A..B) :- !.
domain_part(N, N..N) :- integer(N), !.
domain_part(D, _) :- type_error(domain, D).

union_part(P, Acc, Acc \/ P).

%!  chr2pl(+File) is det.
%
%   ECLiPSe's CHR compiler, asked for by the FLUX interpreter: our FLUX
%   kernel is compiled with SWI-Prolog's library(chr) already.
chr2pl(File) :-
    debug(legacy(ecl), "ECLiPSe chr2pl(~q): FLUX is prolog/legacy/lib/flux.pl", [File]).
