# The fields of proto/momentum/task.proto, flattened; empty q0 = the model's neutral pose.
string name
int32 intervals                          # N; the horizon has N + 1 knots
float64 dt
float64[] q0
float64[] qd0
float64[] qdd0
bool from_robot                          # start from the robot's state on rt/joint_states (q0, qd0, qdd0 ignored)
EndEffectorGoal[] end_effectors
float64 base_x
float64 base_y
float64 base_weight_x
float64 base_weight_y
Vector3 momentum_rate_linear_weight
Vector3 momentum_rate_angular_weight
float64 com_over_contact_weight
float64[] joint_acceleration_weight
float64 friction_coefficient
float64 terminal_weight
float64 joint_jerk_weight                # s²: w of the integral of |q⃛|² (0: none)
uint8 hessian                            # 0 default (exact), 1 Gauss-Newton, 2 limited-memory, 3 exact
float64 time_budget
int32 max_iterations
float64 tolerance
bool warm_start
uint8 discretization                     # 0 default (cubic), 1 cubic, 2 backward Euler
uint8 actuator_limits                    # 0 default (within limits), 1 within limits, 2 ignore limits
uint8 self_collision                     # 0 default (avoid), 1 avoid, 2 allow
uint8 linear_solver                      # 0 default (supernodal), 1 supernodal (ours), 2 MUMPS
float64 warm_start_shift                 # s: with warm_start, the previous solution advanced by this along time (MPC)
float64 start_time                       # s since the epoch of the plan's t = 0: its trajectories' header.stamp; 0 none
MassChange[] mass_changes              # what the robot carries or how it differs from its URDF (a payload, a moved COM)
