# An assembly plan issued by the planner node. Run `setup` first, then `steps` in order.

std_msgs/Header header         # frame_id "world"; stamp: when it was issued
string plan_id                 # "plan_1", "plan_2", ...: names it in RepairStep / Replan
string parent_id               # the plan it was repaired or re-planned from ("" for PlanAssembly)
string goal_name               # the goal's `name`
string graph                   # "base" or "extended"
string search                  # "lazy", "eager" or "iterative" (base graph)
string cost_model              # "proxy" or "motion"
uint32 seed                    # seed of every random choice
string[] initial               # ids installed before the first step (empty unless re-planned)
SetupTask[] setup              # re-plans: run these before the first step
AssemblyStep[] steps           # one step per missing component
float64 cost                   # total cost (steps and setup tasks, metres-equivalent)
PlanStatistics statistics      # work done to produce it
