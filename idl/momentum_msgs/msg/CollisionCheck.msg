float64 min_distance                     # m, between the checked collision shapes' surfaces
string closest_pair
float64 closest_time                     # s
