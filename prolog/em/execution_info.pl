:- module(execution_info,
          [ action_route/3,           % +Action, -Device, -Code
            routes_by_name/0,
            sensing_value/3,          % +Action, +Outcome, -Value
            exog_from_code/2,         % +Code, -Action
            requested_devices/3,      % +Host, +Port, -Devices
            launch_device/3,          % +Name, +Host, +Port
            app_device/3,             % ?Device, ?Name, ?Generation
            add_cli_route/2,          % +Pattern, +Device
            set_cli_default_device/1  % +Device
          ]).
/** <module> How high-level actions map to devices, and device data back

The application's execution information lives in `user` (main files of
both generations define it there). These predicates are what the C++ cycle
asks before and after it has an action executed.
*/

:- use_module(library(pairs)).
:- use_module(library(lists)).
:- use_module(mqtt, [mqtt_publication/2]).

%!  app_device(?Device, ?Name, ?Generation) is nondet.
%
%   The application asked for Device (as its main file names it: `rcx`,
%   `clima07([quiet])`), which the environment manager runs as Name;
%   Generation is `legacy` (2002-2015 load_device/3) or `modern`
%   (2024-25 load_devices/1). Recorded by requested_devices/3.
:- dynamic app_device/3.

%!  cli_route(?Pattern, ?Device) is nondet.
%!  cli_default_device(?Device) is semidet.
%
%   The command line's routing (issue 12): `--route PATTERN=NAME`, in the
%   order given, and the one `--device` of a run whose application has
%   no how_to_execute/3 (the daemon decides it is the only device).
:- dynamic cli_route/2, cli_default_device/1.

%!  add_cli_route(+Pattern, +Device) is det.
%
%   `--route Pattern=Device`: actions that Pattern (variables match
%   anything: `look(_)`) subsumes go to Device, before anything the
%   application says.
add_cli_route(Pattern, Device) :-
    assertz(cli_route(Pattern, Device)).

%!  set_cli_default_device(+Device) is det.
%
%   Every action no --route names goes to Device, unless the application
%   has how_to_execute/3 (then its rules route them).
set_cli_default_device(Device) :-
    retractall(cli_default_device(_)),
    assertz(cli_default_device(Device)).

%!  action_route(+Action, -Device, -Code) is det.
%
%   Device executes Action as the low-level Code. First the command
%   line's --route table (Code is the action itself); then the
%   application's mqtt_action/3 (device `mqtt`, the broker: Code is
%   mqtt_publish(Topic, Payload), prolog/em/mqtt.pl); then the
%   application's how_to_execute/3:
%
%     - An application that asked for devices in the 2002-2015 way gets
%       the old environment manager's rule: the first how_to_execute/3
%       answer whose device is one the application runs (a compound
%       device such as `clima07(_)` unifying with the one started);
%       else the `simulator`, when it runs; else the first answer (whose
%       device is not there: the action fails, as it did).
%     - Otherwise the first answer (its device named by its name when it
%       is compound); with no clause, the embedded device `internal`
%       executes the action itself (our own bare domains), or the only
%       --device of the command line when there is one.
action_route(Action, Device, Action) :-
    cli_route(Pattern, Device0),
    subsumes_term(Pattern, Action),
    !,
    Device = Device0.
action_route(Action, mqtt, Code) :-
    mqtt_publication(Action, Code),
    !.
action_route(Action, Device, Code) :-
    current_predicate(user:how_to_execute/3),   % no exception per action when absent
    app_device(_, _, legacy),
    !,
    (   user:how_to_execute(Action, Wanted, Code0),
        app_device(Wanted, Name, _)
    ->  Device = Name, Code = Code0
    ;   app_device(simulator, Name, _)
    ->  Device = Name, Code = Action
    ;   user:how_to_execute(Action, Wanted, Code0)
    ->  route_name(Wanted, Device), Code = Code0
    ;   Device = internal, Code = Action
    ).
action_route(Action, Device, Code) :-
    current_predicate(user:how_to_execute/3),
    user:how_to_execute(Action, Wanted, Code0),
    !,
    route_name(Wanted, Device),
    Code = Code0.
action_route(Action, Device, Action) :-
    cli_default_device(Device0),
    \+ current_predicate(user:how_to_execute/3),
    !,
    Device = Device0.
action_route(Action, internal, Action).

%!  routes_by_name is semidet.
%
%   action_route/3 routes every action by its name and arity alone, as
%   its own code: the application has no how_to_execute/3 and no
%   mqtt_action/3, and every --route pattern is a name whose arguments
%   are distinct variables (`pong(_)`, `tick`). The cycle then asks
%   action_route/3 once per name and arity instead of once per action.
routes_by_name :-
    \+ current_predicate(user:how_to_execute/3),
    \+ clause(user:mqtt_action(_, _, _), _),
    forall(cli_route(Pattern, _), most_general(Pattern)).

most_general(Pattern) :-
    callable(Pattern),
    functor(Pattern, Name, Arity),
    functor(General, Name, Arity),
    Pattern =@= General.

%   The environment manager's name of a device term (unbound: internal).
route_name(Wanted, Name) :-
    (   var(Wanted) -> Name = internal
    ;   atom(Wanted) -> Name = Wanted
    ;   compound(Wanted) -> functor(Wanted, Name, _)
    ;   format(atom(Name), "~w", [Wanted])
    ).

%!  sensing_value(+Action, +Outcome, -Value) is det.
%
%   Value is the domain's reading of the device Outcome for Action
%   (translateSensing/3 of the 2002-2015 files, translate_sensing/3 of the
%   newer ones); the outcome itself when the domain gives none.
sensing_value(Action, Outcome, Value) :-
    (   defined_call(translateSensing(Action, Outcome, V0))
    ->  Value = V0
    ;   defined_call(translate_sensing(Action, Outcome, V1))
    ->  Value = V1
    ;   Value = Outcome
    ).

%!  exog_from_code(+Code, -Action) is semidet.
%
%   Action is the exogenous action a device reported as Code
%   (translateExogAction/2, translate_exog/2, or Code itself when it is an
%   exogenous action of the domain). Fails for codes the domain does not know.
exog_from_code(Code, Action) :-
    (   defined_call(translateExogAction(Code, A0))
    ->  Action = A0
    ;   defined_call(translate_exog(Code, A1))
    ->  Action = A1
    ;   Action = Code
    ),
    defined_call(exog_action(Action)).

defined_call(Goal) :-
    functor(Goal, Name, Arity),
    current_predicate(user:Name/Arity),
    user:Goal,
    !.

%!  requested_devices(+Host, +Port, -Devices) is det.
%
%   Devices lists the device managers the application asks for, in its
%   order, as device(Name, Generation, Command) terms, Host:Port being where
%   the environment manager listens:
%
%     - 2002-2015 main files define load_device(Env, Command, [Host, Port]):
%       Command is the shell line the clause builds (the address is in it
%       already); Generation is `legacy`.
%     - 2024-25 main files define load_devices(Names) and
%       load_device(Env, Host:Port, Options), whose body starts the process
%       itself. A standard name the legacy layer knows gives its command
%       (Generation `legacy`, address included); any other gives
%       Generation `modern` and Command '': the daemon starts its own
%       device of that name, or else runs the clause with launch_device/3.
%
%   A clause that raises is reported and skipped: a device that cannot be
%   started must not keep the others from starting.
requested_devices(Host, Port, Devices) :-
    retractall(app_device(_, _, _)),
    (   modern_generation
    ->  modern_devices(Host, Port, Devices)
    ;   legacy_devices(Host, Port, Devices)
    ).

%!  launch_device(+Name, +Host, +Port) is semidet.
%
%   Runs the 2024-25 application's own load_device(Name, Host:Port, Options)
%   clause, which starts the device manager process. Fails (after printing
%   the error) when the clause fails or raises.
launch_device(Name, Host, Port) :-
    clause(user:load_device(Name, Host:Port, _Options), Body),
    launch_body(Body, Goal),
    catch(user:Goal, Error, ( print_message(error, Error), fail )),
    !.

%   The clause's body, its process_create/3 going through the legacy
%   layer (when loaded), which leaves out the terminal the clause opens and
%   runs a Prolog device manager under indigologd's dev_gen.
launch_body(Body, Body) :-
    \+ current_predicate(legacy_devices:create_device_process/3),
    !.
launch_body(Var, Var) :- var(Var), !.
launch_body((A, B), (A1, B1)) :- !, launch_body(A, A1), launch_body(B, B1).
launch_body((A ; B), (A1 ; B1)) :- !, launch_body(A, A1), launch_body(B, B1).
launch_body((A -> B), (A1 -> B1)) :- !, launch_body(A, A1), launch_body(B, B1).
launch_body(process_create(E, A, O), legacy_devices:create_device_process(E, A, O)) :- !.
launch_body(G, G).

modern_generation :-
    current_predicate(user:load_devices/1),
    !.
modern_generation :-
    current_predicate(user:load_device/3),
    clause(user:load_device(_, Address, _), _),
    nonvar(Address),
    Address = _:_,
    !.

modern_devices(Host, Port, Devices) :-
    (   current_predicate(user:load_devices/1),
        catch(user:load_devices(Names), Error, (print_message(error, Error), fail)),
        is_list(Names)
    ->  true
    ;   findall(Name, ( clause(user:load_device(Name, _, _), _), atom(Name) ), Names0),
        list_to_set(Names0, Names)
    ),
    findall(Device, ( member(Name, Names), modern_device(Name, Host, Port, Device) ), Devices),
    forall(member(device(Name, _, _), Devices), assertz(app_device(Name, Name, modern))).

%   A standard device name runs indigologd's own device, when the legacy
%   layer (prolog/legacy/devices.pl) knows the name; else the C++ side
%   decides (its own executable of that name, or the application's clause).
modern_device(Name, Host, Port, device(Name, legacy, Command)) :-
    current_predicate(legacy_devices:standard_device/4),
    legacy_devices:standard_device(Name, Host, Port, Command),
    !.
modern_device(Name, _, _, device(Name, modern, '')).

legacy_devices(Host, Port, Devices) :-
    (   current_predicate(user:load_device/3)
    ->  findall(Env-device(Name, legacy, Command),
                ( clause(user:load_device(Env, Command0, Address), Body),
                  Address = [Host, Port],
                  catch(( user:Body, command_text(Command0, Command) ), Error,
                        ( print_message(error, Error), fail )),
                  route_name(Env, Name) ),
                Pairs0),
        list_to_set(Pairs0, Pairs),
        forall(member(Env-device(Name, _, _), Pairs), assertz(app_device(Env, Name, legacy))),
        pairs_values(Pairs, Devices0),
        list_to_set(Devices0, Devices)
    ;   Devices = []
    ).

%   The shell line for a main file's own command; the legacy layer, when
%   loaded, takes off the terminal it opened (`xterm -e ...`) and puts
%   indigologd's devices in place of the old Prolog device managers.
command_text(Command0, Command) :-
    (   atom(Command0) -> Command1 = Command0
    ;   string(Command0) -> atom_string(Command1, Command0)
    ;   is_list(Command0) -> atomic_list_concat(Command0, ' ', Command1)
    ;   type_error(device_command, Command0)
    ),
    (   current_predicate(legacy_devices:device_command/2)
    ->  legacy_devices:device_command(Command1, Command)
    ;   Command = Command1
    ).
