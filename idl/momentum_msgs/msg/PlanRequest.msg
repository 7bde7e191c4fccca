string request_id
string client_id
string target_daemon_id                  # empty: any daemon
TaskSpec task
