float64 max_ratio
string worst_input
int32 worst_knot
