string ipopt_status
int32 iterations
float64 wall_time
float64 cpu_time
float64 objective
float64 constraint_violation
float64 function_evaluation_time
float64 solver_time
bool warm_started
float64 dynamic_consistency
float64 queue_time
float64 linear_solver_time               # s of solver_time in Ipopt's KKT solves (MUMPS)
float64 reference_dynamic_consistency    # N m, on the cubic Hermite the controller tracks
float64 hessian_evaluation_time          # s of function_evaluation_time in the Lagrangian Hessian
