string request_id
string client_id
string target_daemon_id                  # empty: any daemon (one of them plans it)
string model_hash                        # empty: any model; else only a daemon serving it plans it
TaskSpec task
