# Unreachable storage: the single square with a partition wall between the storage area and
# the rest of the room, the robot on the far side. Every RetrieveComponent is impassable:
# `plan --cost motion` exits 1 with INFEASIBLE naming the component and the sub-task.
# Made by asm_planner/tools/make_scenarios.sh.
name: unreachable_storage
structure:
  node_size: [0.3, 0.3, 0.3]
  beam_section: [0.1, 0.1]
  nodes:
    - {id: n0_0, position: [0, 0, 0.5]}
    - {id: n1_0, position: [2, 0, 0.5]}
    - {id: n0_1, position: [0, 2, 0.5]}
    - {id: n1_1, position: [2, 2, 0.5]}
  beams:
    - {id: bx0_0, nodes: [n0_0, n1_0]}
    - {id: bx0_1, nodes: [n0_1, n1_1]}
    - {id: by0_0, nodes: [n0_0, n0_1]}
    - {id: by1_0, nodes: [n1_0, n1_1]}
placement: {x: 2.15, y: 9, yaw: 0}
environment:
  bounds: {min: [0, 0], max: [6.3, 13.15]}
  wall_thickness: 0.2
  wall_height: 2
  obstacles:
    - {id: partition, center: [3.15, 7.6], size: [6.3, 0.2], yaw: 0, height: 2}
    - {id: crate, center: [0.6, 12.55], size: [0.8, 0.6], yaw: 0, height: 0.8}
    - {id: pillar, center: [6, 8.15], size: [0.3, 0.3], yaw: 0, height: 2}
  storage:
    area: {min: [0, 0], max: [6.3, 6.85]}
    slots:
      - {component: n0_0, pose: {x: 5.85, y: 0.8, yaw: 1.570796}}
      - {component: n1_0, pose: {x: 5.85, y: 1.4, yaw: 1.570796}}
      - {component: n0_1, pose: {x: 5.85, y: 2, yaw: 1.570796}}
      - {component: n1_1, pose: {x: 5.85, y: 2.6, yaw: 1.570796}}
      - {component: bx0_0, pose: {x: 5.85, y: 3.9, yaw: 1.570796}}
      - {component: bx0_1, pose: {x: 2.169965, y: 1.5, yaw: -1.570796}}
      - {component: by0_0, pose: {x: 2.169965, y: 3.5, yaw: -1.570796}}
      - {component: by1_0, pose: {x: 2.169965, y: 5.5, yaw: -1.570796}}
robots:
  manipulator:
    footprint: [1, 0.8]
    reach: 1.2
    approach_standoff: 1
    approach_positions: 2
    max_speed: 0.5
    start: {x: 3.15, y: 8.25, yaw: 0}
  crane:
    workspace: {min: [0.3, 7.15], max: [6, 12.85]}
    max_reposition: 0.5
planner:
  graph: extended
  search: lazy
  internal_rule: unreachable
  seed: 0
  manipulation_cost: 2
  time_limit: 60
