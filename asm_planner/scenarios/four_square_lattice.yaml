# Four-square lattice (2 x 2): 9 nodes and 12 beams (21 components) in a 12 x 10 m room.
#
# Started from `rosrun asm_planner lattice 2 2` and finished by hand: room,
# storage strip and obstacles placed for a tight but feasible layout (free corridors of
# at least 1.6 m around the structure and between storage and structure).
# Schema: asm_planner/README.md (goal file). Units: metres, radians, seconds.

name: four_square_lattice

# The structure, in its own frame: a 2 x 2 lattice of 2 m cells. Nodes are 0.3 m cubes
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
    - {id: n0_2, position: [0, 4, 0.5]}
    - {id: n1_2, position: [2, 4, 0.5]}
    - {id: n2_2, position: [4, 4, 0.5]}
  beams:
    - {id: bx0_0, nodes: [n0_0, n1_0]}
    - {id: bx1_0, nodes: [n1_0, n2_0]}
    - {id: bx0_1, nodes: [n0_1, n1_1]}
    - {id: bx1_1, nodes: [n1_1, n2_1]}
    - {id: bx0_2, nodes: [n0_2, n1_2]}
    - {id: bx1_2, nodes: [n1_2, n2_2]}
    - {id: by0_0, nodes: [n0_0, n0_1]}
    - {id: by1_0, nodes: [n1_0, n1_1]}
    - {id: by2_0, nodes: [n2_0, n2_1]}
    - {id: by0_1, nodes: [n0_1, n0_2]}
    - {id: by1_1, nodes: [n1_1, n1_2]}
    - {id: by2_1, nodes: [n2_1, n2_2]}

# Node n0_0 stands at (4, 4.15): the structure covers x 3.85..8.15, y 4..8.3.
placement: {x: 4, y: 4.15, yaw: 0}

environment:
  # Inner faces of the walls: a 12 x 10 m room.
  bounds: {min: [0, 0], max: [12, 10]}
  wall_thickness: 0.2
  wall_height: 2.0
  # Boxes on the floor, each at least 1.6 m from the structure so that the robot
  # (1.0 x 0.8 m) can drive all the way round it.
  obstacles:
    # A crate against the west wall.
    - {id: crate, center: [1.2, 6], size: [1, 0.6], yaw: 0, height: 1}
    # A pillar east of the structure.
    - {id: pillar, center: [10.5, 5], size: [0.4, 0.4], yaw: 0, height: 2}
    # A pallet in the north-west corner.
    - {id: pallet, center: [1.5, 9.4], size: [1.2, 0.8], yaw: 0, height: 0.3}
    # A cabinet turned in the north-east corner.
    - {id: cabinet, center: [11, 9.3], size: [1.2, 0.8], yaw: 0.3, height: 1.8}
  # Components wait along the south wall: nodes in the northern row, then beams lying along x.
  storage:
    area: {min: [0.3, 0.3], max: [11.7, 2.3]}
    slots:
      - {component: n0_0, pose: {x: 0.6, y: 2.05, yaw: 0}}
      - {component: n1_0, pose: {x: 1.2, y: 2.05, yaw: 0}}
      - {component: n2_0, pose: {x: 1.8, y: 2.05, yaw: 0}}
      - {component: n0_1, pose: {x: 2.4, y: 2.05, yaw: 0}}
      - {component: n1_1, pose: {x: 3, y: 2.05, yaw: 0}}
      - {component: n2_1, pose: {x: 3.6, y: 2.05, yaw: 0}}
      - {component: n0_2, pose: {x: 4.2, y: 2.05, yaw: 0}}
      - {component: n1_2, pose: {x: 4.8, y: 2.05, yaw: 0}}
      - {component: n2_2, pose: {x: 5.4, y: 2.05, yaw: 0}}
      - {component: bx0_0, pose: {x: 1.3, y: 1.55, yaw: 0}}
      - {component: bx1_0, pose: {x: 3.3, y: 1.55, yaw: 0}}
      - {component: bx0_1, pose: {x: 5.3, y: 1.55, yaw: 0}}
      - {component: bx1_1, pose: {x: 7.3, y: 1.55, yaw: 0}}
      - {component: bx0_2, pose: {x: 9.3, y: 1.55, yaw: 0}}
      - {component: bx1_2, pose: {x: 1.3, y: 1.05, yaw: 0}}
      - {component: by0_0, pose: {x: 3.3, y: 1.05, yaw: 0}}
      - {component: by1_0, pose: {x: 5.3, y: 1.05, yaw: 0}}
      - {component: by2_0, pose: {x: 7.3, y: 1.05, yaw: 0}}
      - {component: by0_1, pose: {x: 9.3, y: 1.05, yaw: 0}}
      - {component: by1_1, pose: {x: 1.3, y: 0.55, yaw: 0}}
      - {component: by2_1, pose: {x: 3.3, y: 0.55, yaw: 0}}

robots:
  # Skid-steer mobile manipulator (ATRV-2 like).
  manipulator:
    footprint: [1.0, 0.8]
    reach: 1.2
    approach_standoff: 1.0
    approach_positions: 2
    max_speed: 0.5
    # Between the storage strip and the structure, facing east.
    start: {x: 6, y: 3.15, yaw: 0}
  # Overhead crane: braces and repositions the partial structure.
  crane:
    workspace: {min: [1, 2.5], max: [11, 9.5]}
    max_reposition: 0.5

planner:
  graph: extended
  search: lazy
  seed: 0
  manipulation_cost: 2.0
  time_limit: 60.0
