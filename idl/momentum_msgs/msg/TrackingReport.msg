# The controller's view of a running plan, at >= 50 Hz on rt/momentum/tracking_report.
float64 t                                # s since the plan started (plant time)
string[] end_effector_names
float64[] end_effector_errors            # m, robot vs plan
float64 lean                             # tilt of the body from vertical, rad
float64 lean_x
float64 lean_y
float64 ball_x                           # m, {I}
float64 ball_y
float64 linear_momentum                  # |h_lin|, kg m/s
float64 angular_momentum                 # |h_ang| about the COM, kg m^2/s
