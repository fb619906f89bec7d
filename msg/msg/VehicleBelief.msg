# What the planner believes about one other vehicle: which kind of driver it is, from how
# well each hypothesis predicted what the vehicle did since the last decision, and the
# desired speed it estimates (DESIGN.md: tracks -> beliefs -> game).

uint32 id                    # vehicle id (as in VehicleState.id)
float64 p_player             # probability it plays the game (follows the equilibrium)
float64 p_follower           # probability it is a follower (IDM-like: keeps its lane, reacts to its
                             # leader, does not yield to the ego)
float64 p_constant_speed     # probability it keeps its speed whatever happens
string most_likely           # "player", "follower" or "constant_speed"
float64 desired_speed        # [m/s] estimated (the announced one when VehicleState.desired_speed is set)
uint32 updates               # observations the belief rests on (0 = the prior only)
bool predicted               # true: this decision's game held it to its most likely model's prediction
                             # (a non-strategic vehicle) instead of optimising its action
