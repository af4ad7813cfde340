# No structure section.
name: minimal
placement: {x: 3, y: 5, yaw: 0}
environment:
  bounds: {min: [0, 0], max: [8, 10]}
  obstacles:
    - {id: crate, center: [7, 9], size: [0.6, 0.4]}
  storage:
    area: {min: [0, 0], max: [8, 2]}
    slots:
      - {component: n0, pose: {x: 0.5, y: 1.5}}
      - {component: n1, pose: {x: 1.5, y: 1.5}}
      - {component: n2, pose: {x: 2.5, y: 1.5}}
      - {component: n3, pose: {x: 3.5, y: 1.5}}
      - {component: b0, pose: {x: 1, y: 0.5}}
      - {component: b1, pose: {x: 3, y: 0.5}}
      - {component: b2, pose: {x: 5, y: 0.5}}
      - {component: b3, pose: {x: 7, y: 0.5}}
robots:
  manipulator:
    start: {x: 4, y: 3.5, yaw: 0}
planner:
  graph: extended
  search: lazy
