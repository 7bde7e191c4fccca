string daemon_id
string version
string model_hash                        # momentum::modelIdentity: of the model config and URDF served
string model_name                        # the URDF's robot name
uint32 workers
uint32 workers_busy
uint32 queue_depth
uint32 queue_limit
uint64 jobs_done
uint64 jobs_failed
float64 uptime
bool accepting
