# Steers a running re-planning loop (momentum-controller replan --loop-id ID) from another process:
# its goals from now on, or a cancel (the robot balances in place where it stands, and the loop
# re-plans no more). A loop acts on the messages with its own id only.
string loop_id
bool cancel
TaskSpec task                            # its end_effectors and base goals become the loop's (not with cancel)
