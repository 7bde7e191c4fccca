# A plan, or why there is none. status: the numbers of plan.proto's Status.
uint8 OK=1
uint8 TIMEOUT=2
uint8 INVALID_REQUEST=3
uint8 INFEASIBLE=4
uint8 CANCELLED=5
uint8 INTERNAL_ERROR=6
uint8 BUSY=7
uint8 SHUTTING_DOWN=8
string request_id
float64 start_time                       # s since the epoch of t = 0 (the task's; its trajectories' header.stamp); 0 none
string client_id
string daemon_id
uint8 status
string message
string[] warnings                        # a goal not reached, a dt below the controller's tick, ...
string task_name
string[] joint_names
string[] end_effector_names
float64 dt
Knot[] knots
SolveStatistics statistics
GoalErrors goal_errors
ActuatorCheck actuator_check
CollisionCheck collision_check
