/*  Stands for the legacy environment manager (Env/env_man.pl): the
    daemon's C++ environment manager starts the devices load_device/3 asks for.
    Its execute_action/5, called by Prolog agents (FLUX), is
    prolog/legacy/agent.pl's.
*/
:- legacy_loader:note_component(env_man).
:- use_module('../agent').
