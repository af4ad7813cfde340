# Four-square lattice: 9 nodes and 12 beams (21 components), the paper's scenario 3.
# Made by asm_planner/tools/make_scenarios.sh from `lattice W H --margin 2`: the room fits
# the structure with 2 m of floor around it (tight for a 1.0 x 0.8 m robot standing 1 m
# from a component) and a storage area along the south wall: columns of slots facing lanes
# wide enough to back out and turn round with a beam; obstacles placed by hand; the crane
# spans the assembly area.
# Schema: asm_planner/README.md. Units: metres, radians.
name: four_square_lattice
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
placement: {x: 2.15, y: 13, yaw: 0}
environment:
  bounds: {min: [0, 0], max: [8.3, 19.15]}
  wall_thickness: 0.2
  wall_height: 2
  obstacles:
    - {id: crate, center: [0.6, 18.55], size: [0.8, 0.6], yaw: 0, height: 0.8}
    - {id: pillar, center: [8, 12.15], size: [0.3, 0.3], yaw: 0, height: 2}
    - {id: pallet, center: [7.6, 18.65], size: [1, 0.6], yaw: 0, height: 0.3}
    - {id: cabinet, center: [0.35, 12.05], size: [0.4, 1], yaw: 0, height: 1.8}
  storage:
    area: {min: [0, 0], max: [8.3, 10.85]}
    slots:
      - {component: n0_0, pose: {x: 7.85, y: 0.8, yaw: 1.570796}}
      - {component: n1_0, pose: {x: 7.85, y: 1.4, yaw: 1.570796}}
      - {component: n2_0, pose: {x: 7.85, y: 2, yaw: 1.570796}}
      - {component: n0_1, pose: {x: 7.85, y: 2.6, yaw: 1.570796}}
      - {component: n1_1, pose: {x: 7.85, y: 3.2, yaw: 1.570796}}
      - {component: n2_1, pose: {x: 7.85, y: 3.8, yaw: 1.570796}}
      - {component: n0_2, pose: {x: 7.85, y: 4.4, yaw: 1.570796}}
      - {component: n1_2, pose: {x: 7.85, y: 5, yaw: 1.570796}}
      - {component: n2_2, pose: {x: 7.85, y: 5.6, yaw: 1.570796}}
      - {component: bx0_0, pose: {x: 7.85, y: 6.9, yaw: 1.570796}}
      - {component: bx1_0, pose: {x: 7.85, y: 8.9, yaw: 1.570796}}
      - {component: bx0_1, pose: {x: 4.169965, y: 1.5, yaw: -1.570796}}
      - {component: bx1_1, pose: {x: 4.169965, y: 3.5, yaw: -1.570796}}
      - {component: bx0_2, pose: {x: 4.169965, y: 5.5, yaw: -1.570796}}
      - {component: bx1_2, pose: {x: 4.169965, y: 7.5, yaw: -1.570796}}
      - {component: by0_0, pose: {x: 4.169965, y: 9.5, yaw: -1.570796}}
      - {component: by1_0, pose: {x: 3.569965, y: 1.5, yaw: 1.570796}}
      - {component: by2_0, pose: {x: 3.569965, y: 3.5, yaw: 1.570796}}
      - {component: by0_1, pose: {x: 3.569965, y: 5.5, yaw: 1.570796}}
      - {component: by1_1, pose: {x: 3.569965, y: 7.5, yaw: 1.570796}}
      - {component: by2_1, pose: {x: 3.569965, y: 9.5, yaw: 1.570796}}
robots:
  manipulator:
    footprint: [1, 0.8]
    reach: 1.2
    approach_standoff: 1
    approach_positions: 2
    max_speed: 0.5
    start: {x: 4.15, y: 11.85, yaw: 0}
  crane:
    workspace: {min: [0.3, 11.15], max: [8, 18.85]}
    max_reposition: 0.5
planner:
  graph: extended
  search: lazy
  internal_rule: unreachable
  seed: 0
  manipulation_cost: 2
  time_limit: 60
