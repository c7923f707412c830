/*  Build-time tool, not loaded by the daemon: compiles indigologd's own
    Prolog (prolog/indigologd.pl and what it loads) into a saved state, so
    that the daemon starts by mapping compiled code instead of compiling
    ~40 source files (most of its start-up CPU).

        swipl -q --no-packs -g "indigologd_save_state:save_indigologd_state('prolog/indigologd.pl', 'OUT')" \
              -t halt daemon/prolog/save_state.pl

    The state is written to OUT only (in the build tree), never beside the
    sources. prolog::Runtime uses it only while it is newer than every
    source file (else it loads the sources, as without a state).
*/
:- module(indigologd_save_state, [save_indigologd_state/2]).

%!  save_indigologd_state(+Source, +Out) is det.
%
%   Loads Source into module user and saves the state to Out.
% No initialization/1 here, and goal(true): a state keeps the goals it was
% started with, and the daemon must not run this one when it starts from it.
save_indigologd_state(Source, Out) :-
    % Read by prolog/legacy/legacy.pl: its imports into user are made when
    % the state starts, not saved in it.
    create_prolog_flag(indigologd_saving_state, true, [type(boolean)]),
    load_files(user:Source, [silent(true)]),
    set_prolog_flag(indigologd_saving_state, false),
    % SWI's library index, kept in the state (prolog/daemon/library_index.pl).
    library_index:capture_library_index,
    % class(development): the state keeps the flags of a normal start
    % (autoload on, so a domain's calls to libraries still autoload).
    % The temporary name and the rename keep a half-written state from
    % ever being used.
    atom_concat(Out, '.tmp', Tmp),
    qsave_program(Tmp, [class(development), stand_alone(false), init_file(none),
                        autoload(false), goal(true), toplevel(halt), verbose(false)]),
    rename_file(Tmp, Out).
