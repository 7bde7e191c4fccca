# At the end of each plan (after settling), on rt/momentum/tracking_summary.
string task_name
string[] end_effector_names
float64[] rms_errors                     # m
float64[] max_errors                     # m
float64[] final_errors                   # m, vs the plan's last knot
float64 max_lean                         # rad
float64 final_ball_x
float64 final_ball_y
float64 final_linear_momentum
float64 final_angular_momentum
float64 duration                         # s
bool fallen
bool preempted                           # a newer plan took over before this one ended
