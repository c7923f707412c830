/*  Stands for the legacy environment manager (Env/env_man.pl): the
    daemon's C++ environment manager starts the devices load_device/3 asks for.
*/
:- legacy_loader:note_component(env_man).
