float64 t
float64[] q
float64[] qd
float64[] qdd
Vector3 com
Vector3 com_velocity
Vector3 com_acceleration
Vector3 contact_force
float64 contact_torque_z
Vector3 linear_momentum
Vector3 angular_momentum
Vector3 linear_momentum_rate
Vector3 angular_momentum_rate
Vector3[] end_effector_positions
Quaternion[] end_effector_orientations
float64[] actuator_inputs
float64[] qdd_mid                     # Hermite–Simpson plans: q̈ at the midpoint of the interval ending here (empty otherwise, and at knot 0)
