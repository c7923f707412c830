:- module(execution_info,
          [ action_route/3,           % +Action, -Device, -Code
            sensing_value/3,          % +Action, +Outcome, -Value
            exog_from_code/2,         % +Code, -Action
            requested_devices/3,      % +Host, +Port, -Devices
            launch_device/3           % +Name, +Host, +Port
          ]).
/** <module> How high-level actions map to devices, and device data back

The application's execution information lives in `user` (main files of
both generations define it there). These predicates are what the C++ cycle
asks before and after it has an action executed.
*/

%!  action_route(+Action, -Device, -Code) is det.
%
%   Device executes Action as the low-level Code, by the application's
%   how_to_execute/3. With no such clause, the embedded device `internal`
%   executes the action itself.
action_route(Action, Device, Code) :-
    current_predicate(user:how_to_execute/3),   % no exception per action when absent
    user:how_to_execute(Action, Device, Code),
    !.
action_route(Action, internal, Action).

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
    catch(user:load_device(Name, Host:Port, _Options), Error,
          ( print_message(error, Error), fail )),
    !.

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
    findall(Device, ( member(Name, Names), modern_device(Name, Host, Port, Device) ), Devices).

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
    ->  findall(device(Name, legacy, Command),
                ( clause(user:load_device(Name, Command0, Address), Body),
                  Address = [Host, Port],
                  catch(( user:Body, command_text(Command0, Command) ), Error,
                        ( print_message(error, Error), fail )) ),
                Devices0),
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
