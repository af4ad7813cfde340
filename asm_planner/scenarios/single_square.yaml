# Single square: 4 nodes and 4 beams (8 components) in an 8 x 7.5 m room.
#
# Started from `rosrun asm_planner lattice 1 1` and finished by hand: room,
# storage strip and obstacles placed for a tight but feasible layout (free corridors of
# at least 1.6 m around the structure and between storage and structure).
# Schema: asm_planner/README.md (goal file). Units: metres, radians, seconds.

name: single_square

# The structure, in its own frame: a 1 x 1 lattice of 2 m cells. Nodes are 0.3 m cubes
# with their centres 0.5 m above the floor; beams are 0.1 x 0.1 m, 1.7 m long between nodes.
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

# Node n0_0 stands at (3, 3.65): the structure covers x 2.85..5.15, y 3.5..5.8.
placement: {x: 3, y: 3.65, yaw: 0}

environment:
  # Inner faces of the walls: a 8 x 7.5 m room.
  bounds: {min: [0, 0], max: [8, 7.5]}
  wall_thickness: 0.2
  wall_height: 2.0
  # Boxes on the floor, each at least 1.6 m from the structure so that the robot
  # (1.0 x 0.8 m) can drive all the way round it.
  obstacles:
    # A crate in the north-west corner.
    - {id: crate, center: [0.8, 6.6], size: [0.8, 0.6], yaw: 0, height: 0.8}
    # A pillar near the east wall.
    - {id: pillar, center: [7.3, 4.5], size: [0.3, 0.3], yaw: 0, height: 2}
  # Components wait along the south wall: nodes in the northern row, then beams lying along x.
  storage:
    area: {min: [0.3, 0.3], max: [7.7, 1.8]}
    slots:
      - {component: n0_0, pose: {x: 0.6, y: 1.55, yaw: 0}}
      - {component: n1_0, pose: {x: 1.2, y: 1.55, yaw: 0}}
      - {component: n0_1, pose: {x: 1.8, y: 1.55, yaw: 0}}
      - {component: n1_1, pose: {x: 2.4, y: 1.55, yaw: 0}}
      - {component: bx0_0, pose: {x: 1.3, y: 1.05, yaw: 0}}
      - {component: bx0_1, pose: {x: 3.3, y: 1.05, yaw: 0}}
      - {component: by0_0, pose: {x: 5.3, y: 1.05, yaw: 0}}
      - {component: by1_0, pose: {x: 1.3, y: 0.55, yaw: 0}}

robots:
  # Skid-steer mobile manipulator (ATRV-2 like).
  manipulator:
    footprint: [1.0, 0.8]
    reach: 1.2
    approach_standoff: 1.0
    approach_positions: 2
    max_speed: 0.5
    # Between the storage strip and the structure, facing east.
    start: {x: 4, y: 2.65, yaw: 0}
  # Overhead crane: braces and repositions the partial structure.
  crane:
    workspace: {min: [0.5, 2], max: [7.5, 7]}
    max_reposition: 0.5

planner:
  graph: extended
  search: lazy
  seed: 0
  manipulation_cost: 2.0
  time_limit: 60.0
