# A job's progress, at most 10 Hz while it runs; also the daemon's answer to a retried request
# that it already holds.
uint8 QUEUED=1
uint8 RUNNING=2
string request_id
string client_id
string daemon_id
uint8 state
int32 iteration
float64 objective
float64 infeasibility                    # max constraint violation of the current iterate
float64 elapsed                          # s since the daemon received the request
