# Two squares side by side: 6 nodes and 7 beams (13 components) in a 10 x 8 m room.
#
# Started from `rosrun asm_planner lattice 2 1` and finished by hand: room,
# storage strip and obstacles placed for a tight but feasible layout (free corridors of
# at least 1.6 m around the structure and between storage and structure).
# Schema: asm_planner/README.md (goal file). Units: metres, radians, seconds.

name: two_squares

# The structure, in its own frame: a 2 x 1 lattice of 2 m cells. Nodes are 0.3 m cubes
# with their centres 0.5 m above the floor; beams are 0.1 x 0.1 m, 1.7 m long between nodes.
structure:
  node_size: [0.3, 0.3, 0.3]
  beam_section: [0.1, 0.1]
  nodes:
    - {id: n0_0, position: [0, 0, 0.5]}
    - {id: n1_0, position: [2, 0, 0.5]}
    - {id: n2_0, position: [4, 0, 0.5]}
    - {id: n0_1, position: [0, 2, 0.5]}
    - {id: n1_1, position: [2, 2, 0.5]}
    - {id: n2_1, position: [4, 2, 0.5]}
  beams:
    - {id: bx0_0, nodes: [n0_0, n1_0]}
    - {id: bx1_0, nodes: [n1_0, n2_0]}
    - {id: bx0_1, nodes: [n0_1, n1_1]}
    - {id: bx1_1, nodes: [n1_1, n2_1]}
    - {id: by0_0, nodes: [n0_0, n0_1]}
    - {id: by1_0, nodes: [n1_0, n1_1]}
    - {id: by2_0, nodes: [n2_0, n2_1]}

# Node n0_0 stands at (3, 4.15): the structure covers x 2.85..7.15, y 4..6.3.
placement: {x: 3, y: 4.15, yaw: 0}

environment:
  # Inner faces of the walls: a 10 x 8 m room.
  bounds: {min: [0, 0], max: [10, 8]}
  wall_thickness: 0.2
  wall_height: 2.0
  # Boxes on the floor, each at least 1.6 m from the structure so that the robot
  # (1.0 x 0.8 m) can drive all the way round it.
  obstacles:
    # A crate against the west wall.
    - {id: crate, center: [0.8, 5.2], size: [0.6, 0.8], yaw: 0, height: 1}
    # A pillar in the north-east corner.
    - {id: pillar, center: [9.3, 7.3], size: [0.4, 0.4], yaw: 0, height: 2}
    # A toolbox turned at an angle, east of the storage strip.
    - {id: toolbox, center: [9.3, 3.1], size: [0.8, 0.6], yaw: 0.5, height: 0.6}
  # Components wait along the south wall: nodes in the northern row, then beams lying along x.
  storage:
    area: {min: [0.3, 0.3], max: [9.7, 2.3]}
    slots:
      - {component: n0_0, pose: {x: 0.6, y: 2.05, yaw: 0}}
      - {component: n1_0, pose: {x: 1.2, y: 2.05, yaw: 0}}
      - {component: n2_0, pose: {x: 1.8, y: 2.05, yaw: 0}}
      - {component: n0_1, pose: {x: 2.4, y: 2.05, yaw: 0}}
      - {component: n1_1, pose: {x: 3, y: 2.05, yaw: 0}}
      - {component: n2_1, pose: {x: 3.6, y: 2.05, yaw: 0}}
      - {component: bx0_0, pose: {x: 1.3, y: 1.55, yaw: 0}}
      - {component: bx1_0, pose: {x: 3.3, y: 1.55, yaw: 0}}
      - {component: bx0_1, pose: {x: 5.3, y: 1.55, yaw: 0}}
      - {component: bx1_1, pose: {x: 7.3, y: 1.55, yaw: 0}}
      - {component: by0_0, pose: {x: 1.3, y: 1.05, yaw: 0}}
      - {component: by1_0, pose: {x: 3.3, y: 1.05, yaw: 0}}
      - {component: by2_0, pose: {x: 5.3, y: 1.05, yaw: 0}}

robots:
  # Skid-steer mobile manipulator (ATRV-2 like).
  manipulator:
    footprint: [1.0, 0.8]
    reach: 1.2
    approach_standoff: 1.0
    approach_positions: 2
    max_speed: 0.5
    # Between the storage strip and the structure, facing east.
    start: {x: 5, y: 3.15, yaw: 0}
  # Overhead crane: braces and repositions the partial structure.
  crane:
    workspace: {min: [0.5, 2.5], max: [9.5, 7.5]}
    max_reposition: 0.5

planner:
  graph: extended
  search: lazy
  seed: 0
  manipulation_cost: 2.0
  time_limit: 60.0
