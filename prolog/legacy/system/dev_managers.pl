/*  Stands for the legacy standard devices (Env/dev_managers.pl):
    device_manager/4 is prolog/legacy/devices.pl, always loaded.
*/
:- legacy_loader:note_component(dev_managers).
