# The operator's answer to an OperatorRequest.

uint8 RETRY=1                # run the failed step (or setup task) again from where it failed
uint8 DONE_BY_HAND=2         # finished by hand: `installed` is the structure now; re-plan from it
uint8 ABORT=3                # stop: the assembly fails

int32 request_id             # the request answered (0: whichever is pending)
uint8 decision               # one of the constants above
string[] installed           # DONE_BY_HAND: ids installed now
string carried               # DONE_BY_HAND: id the robot still holds ("" for none)
string braced                # DONE_BY_HAND: id the crane still braces ("" for none)
string note
