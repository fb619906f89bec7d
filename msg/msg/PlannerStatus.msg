# What the pgame planner decided in one decision cycle, and the evidence for it.
# Published on /planner/status once per decision, right after /ego/command.

std_msgs/Header header       # stamp: the decision time (ROS time; sim time with use_sim_time)
uint64 decision              # decision counter since start, from 0

string manoeuvre             # human-readable ego choice, e.g. "keep_lane a=+1.0", "fallback_brake" or
                             # "minimal_risk_brake a=-6.0" (no action was safe; causes: envelope_*)
float64 acceleration         # [m/s^2] commanded ego acceleration
float64 steering_angle       # [rad] commanded ego front steering angle
int8 lane_change             # PredictedTrajectory.LANE_CHANGE_*: ego lane choice

string solver                # solver in use: "pfo" (exact finite / continuous potential minimisation) or "brd"
string solver_status         # solver's termination status: "optimal", "budget_exhausted", "converged",
                             # "max_iterations", "local_optimum"; "not_run" on fallback
float64 potential            # potential F of the chosen joint profile; NaN on fallback
float64 ne_gap               # max over agents of the best unilateral improvement (0 = exact NE); NaN on fallback
float64 solve_time           # [s] wall time of game build + solve
float64 time_budget          # [s] the solve budget in force
uint32 num_agents            # agents in the game (ego included)
uint32 iterations            # solver iterations (nodes expanded / BRD rounds)
bool budget_exceeded         # true: the solver stopped at time_budget; this is the best solution it found
                             # so far (not proven optimal), still an equilibrium candidate with its ne_gap
float64 optimality_gap       # potential minus the solver's proven lower bound on min F (0 = proven global
                             # minimum; inf when the solver proves no bound: brd, continuous); NaN on fallback

bool fallback                # true: the command is the safe fallback (brake, hold lane), not a game solution
string fallback_reason       # why ("ego state stale", "traffic never received", "deadline", ...); empty otherwise

uint64 rejected_vehicles     # cumulative count of incoming vehicles rejected by validation
uint64 deadline_overruns     # cumulative count of decisions whose solve hit time_budget (budget_exceeded or
                             # a "deadline" fallback)

# The plan as data (with /planner/path, the ego's planned path, a consumer running its own
# controller needs nothing else)
int32 target_lane            # highway: lane index (0 = rightmost) the decision drives to; -1 on routes
string route                 # intersection: the ego's route; empty on highways
float64 reference_speed      # [m/s] the speed the ego's game tracks (its desired speed); NaN on fallback

# The safety envelope (RSS) that restricts the ego's own strategy set before the game is solved
bool envelope_bound          # true: the envelope removed some of the ego's actions
uint32[] envelope_binding_ids   # the vehicles whose presence removed them, nearest cause first
string[] envelope_rules      # the rule of each binding vehicle, same order: "longitudinal", "lane_change",
                             # "lateral", "crossing", "lane_end" (the end of a lane; its id is the ego's)

# Beliefs about the other vehicles in the scene (tracks and intentions; empty when the
# planner runs without them, parameter `intentions`)
VehicleBelief[] beliefs

PredictedTrajectory[] predictions   # per agent, the ego first

# The inputs this decision was taken from, as the parameters input.ego and input.objects chose
# them: "ego: <type> on <topic>; objects: <type> on <topic>; <reliability>" (topics as resolved,
# after remaps; reliability as input.reliability chose it: "reliable" or "best_effort")
string inputs
# With use_sim_time: the inputs ("ego", "objects") whose sample stamped at this decision's
# instant had not arrived when the bounded wait for it ended (time_budget of wall time); the
# decision used the newest sample it had of each. Empty: every input of the instant was there.
string[] late_inputs
