# A change of one URDF link's mass properties the planner plans with (task.proto's MassChange): the
# link's mass plus added_mass, its COM (the added mass's too) moved by (x, y, z) in the link frame.
string link
float64 added_mass                       # kg, in [0, 1000]
float64 x                                # m, |(x, y, z)| <= 1
float64 y
float64 z
