# One node of the executive's task tree (asm_executive::NodeSnapshot).

uint8 PENDING=0
uint8 RUNNING=1
uint8 SUCCEEDED=2
uint8 FAILED=3
uint8 HALTED=4

int32 index                  # position in TaskTree.nodes (depth-first pre-order)
int32 parent                 # index of the parent (-1: the root)
int32 depth                  # 0 for the root
string name                  # "AssembleComponent", "Goto", ...
string kind                  # "AssembleStructure", "SubTask", "Behaviour", "Sequence", ...
uint8 state                  # one of the constants above
string state_name            # "PENDING", "RUNNING", ...
string params                # parameter summary
string[] handlers            # failure-handler summaries, in order
bool waiting                 # a handler of this node is working (delay, operator, fallback)
string recovery_of           # set when the node is a handler's recovery subtree
string last_failure          # description of the latest failure that reached it ("" for none)
