# What the planner believes about one other vehicle: which kind of driver it is, from how
# well each hypothesis predicted what the vehicle did since the last decision, and the
# desired speed it estimates (DESIGN.md: tracks -> beliefs -> game).

uint32 id                    # vehicle id (as in VehicleState.id)
float64 p_player             # probability it plays the game (follows the equilibrium)
float64 p_follower           # probability it is a follower (IDM-like: keeps its lane, reacts to its
                             # leader, does not yield to the ego)
float64 p_constant_speed     # probability it keeps its speed whatever happens
float64 p_predicted_path     # probability it follows the predicted path a perception stack gave for it
                             # (autoware_perception_msgs/PredictedObjects, input.objects:=predicted_objects:
                             # its most confident path); 0 for a vehicle that comes without one. The four
                             # probabilities sum to 1
string most_likely           # "player", "follower", "constant_speed" or "predicted_path"
float64 desired_speed        # [m/s] estimated (the announced one when VehicleState.desired_speed is set)
uint32 updates               # observations the belief rests on (0 = the prior only)
bool predicted               # true: this decision's game held it to its most likely model's prediction
                             # (a non-strategic vehicle) instead of optimising its action
bool trusted                 # true: trusted to play: player is its most likely kind with p_player >= 0.8
                             # and the equilibrium predicted its mean acceleration within 0.5 m/s^2 at
                             # each of its last 2 updates. At a crossing the safety envelope
                             # then lets it gain speed only for players_accel_time, not for the whole
                             # crossing (a wider safe set for the ego); the first miss withdraws it
