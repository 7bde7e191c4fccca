# Cancels a queued or running job of this client; answered by its PlanResult (CANCELLED, or
# its plan when it had already finished).
string request_id
string client_id
