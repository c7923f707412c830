:- module(execution_info,
          [ action_route/3,           % +Action, -Device, -Code
            sensing_value/3,          % +Action, +Outcome, -Value
            exog_from_code/2          % +Code, -Action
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
    catch(user:how_to_execute(Action, Device, Code), error(existence_error(procedure, _), _), fail),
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
