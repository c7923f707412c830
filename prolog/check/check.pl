:- module(check, []).
/** <module> What indigologd tells the user about an application

Loaded by indigologd.pl with one line. domain_names.pl: what the names of
an application are; app_check.pl: `--check` and the controllers offered;
why_failed.pl: why a run failed; sensing_script.pl: the `--sensing`
script, read with the Prolog reader.
*/

:- use_module(domain_names, []).
:- use_module(app_check, []).
:- use_module(why_failed, []).
:- use_module(sensing_script, []).
