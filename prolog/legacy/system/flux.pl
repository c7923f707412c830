/*  Stands for the 2002-2015 FLUX interpreter (Interpreters/flux/flux.pl,
    with its CHR file fluent.chr, compiled by ECLiPSe's chr2pl): our own
    FLUX kernel, prolog/legacy/lib/flux.pl (SWI-Prolog library(chr) and
    library(clpfd)), in module user with the finite-domain constraints.
    A FLUX main file is a Prolog agent: the daemon runs its main/0 as the
    program legacy_prolog_agent(main) (prolog/legacy/agent.pl), and every
    action the agent has executed is a sensing action for the cycle.
*/
:- legacy_loader:note_component(flux).
:- use_module(library(clpfd)).
:- use_module('../lib/flux').
:- use_module('../agent').
:- op(700, xfx, ::).

:- multifile senses/2.
senses(A, legacy_agent_outcome) :-
    legacy_agent:agent_action(A).

% FLUX's holds(F, Z) (F holds in state Z), not the evaluators'.
holds(F, Z) :-
    legacy_flux:holds(F, Z).
