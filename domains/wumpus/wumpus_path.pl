/*  Path planning for the Wumpus agent: breadth-first search over the
    agent's (square, direction) states, through squares the agent knows
    to be safe. Loaded by wumpus.pl into module user; the domain's
    conditions call plan_path/5 and plan_explore/5 through apply/2.

    Moves: `turn` (clockwise, a quarter) and `moveFwd`; both cost one
    action, so the first plan found has the fewest actions.
*/

%!  plan_path(+From, +Dir, +Targets, +Safe, -Actions) is semidet.
%
%   Actions (oldest first) take the agent from square From facing Dir to
%   one of the squares of Targets, moving only onto squares of Safe.
%   Fewest actions first; [] when From is a target.
plan_path(From, Dir, Targets, Safe, Actions) :-
    sort(Targets, TargetSet),
    sort(Safe, SafeSet),
    (   ord_memberchk(From, TargetSet)
    ->  Actions = []
    ;   TargetSet \== [],
        bfs([s(From, Dir, [])], [From-Dir], TargetSet, SafeSet, Rev),
        reverse(Rev, Actions)
    ).

%!  plan_explore(+From, +Dir, +Targets, +Safe, -Actions) is semidet.
%
%   Like plan_path/5 to a target other than From: a plan with at least
%   one action.
plan_explore(From, Dir, Targets, Safe, Actions) :-
    exclude(==(From), Targets, Others),
    plan_path(From, Dir, Others, Safe, Actions),
    Actions \== [].

%!  first_move(+Planner, +From, +Dir, +Targets, +Safe, -Action) is semidet.
%
%   Action is the first action of the plan Planner (plan_path or
%   plan_explore) finds; fails when the plan is empty or there is none.
first_move(Planner, From, Dir, Targets, Safe, Action) :-
    call(Planner, From, Dir, Targets, Safe, [Action|_]).

% bfs(+Queue, +Seen, +Targets, +Safe, -RevActions): Queue in breadth-first
% order; the first state whose square is a target ends the search.
bfs([s(L, D, Rev)|Queue], Seen, Targets, Safe, Plan) :-
    findall(s(L1, D1, [A|Rev]), wumpus_move(L, D, Safe, A, L1, D1), Next0),
    fresh_states(Next0, Seen, Next, Seen1),
    (   member(s(L1, _, Rev1), Next),
        ord_memberchk(L1, Targets)
    ->  Plan = Rev1
    ;   append(Queue, Next, Queue1),
        bfs(Queue1, Seen1, Targets, Safe, Plan)
    ).

fresh_states([], Seen, [], Seen).
fresh_states([S|Ss], Seen, Fresh, Seen1) :-
    S = s(L, D, _),
    (   memberchk(L-D, Seen)
    ->  Fresh = Fresh1,
        Seen2 = Seen
    ;   Fresh = [S|Fresh1],
        Seen2 = [L-D|Seen]
    ),
    fresh_states(Ss, Seen2, Fresh1, Seen1).

wumpus_move(L, D, Safe, moveFwd, L1, D) :-
    ahead(L, D, L1),
    ord_memberchk(L1, Safe).
wumpus_move(L, D, _, turn, L, D1) :-
    clockwise(D, D1).
