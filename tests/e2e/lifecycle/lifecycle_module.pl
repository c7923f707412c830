% A helper module of the lifecycle domain: halt/0 called here is Prolog's
% own (only module user sees the daemon's halt/0), the at_halt case.
:- module(lifecycle_module, [module_halt/0]).

module_halt :- halt.
