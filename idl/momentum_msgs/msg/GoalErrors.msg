string[] end_effector_names
float64[] position_errors                # m, at the last knot
float64[] orientation_errors             # rad
float64 base_position_error
float64 final_com_offset
float64 final_momentum_norm
float64 final_momentum_rate_norm
float64 ball_travel
float64 final_max_velocity               # max |q̇| at the last knot
