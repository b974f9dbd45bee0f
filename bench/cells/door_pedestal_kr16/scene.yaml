# The door of door_panel_kr16 (make_cells.py writes door.stl there), the KUKA KR 16-2 standing
# on the floor and free to rise on a pedestal up to 0.8 m (robot.bounds.z) while the panel
# slides and turns on its table (vary: both), the objective the executed worst index.
units: {length: m, angle: deg}
robot:
  model: ../../../models/kuka_kr16_2.yaml
  # From the floor the forearm reaching the far rim meets the panel (door_panel_kr16).
  base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  bounds: {z: [0, 0.8]}
  tool:
    xyz: [0, 0, 0.25]
    contact: 5
    shape: {cylinder: {radius: 0.02, height: 0.23}, xyz: [0, 0, 0.115]}
  footprint: {cylinder: {radius: 0.35, height: 0.2}, xyz: [0, 0, -0.1]}
hpa: {threshold: 0.5, samples: 8000000, cell: 0.02, lists: 100, seed: 1}
workpiece:
  mesh: ../door_panel_kr16/door.stl
  paths:
    - {file: ../door_panel_kr16/bead.csv}
  pose: {xyz: [1.2, 0, 0.625], rpy: [0, 0, 0]}
  support: table
  support_inset: 0.01
  bounds: {x: [0.7, 1.6], y: [-0.6, 0.6], yaw: [-90, 90]}
obstacles:
  - {name: table, box: [1.2, 1.4, 0.05], pose: {xyz: [1.2, 0, 0.6]}}
process: {tool_axis: normal, tilt: 10, min_index: 0.4}
placement:
  vary: both
  margin: 0.02
  clearance: 0.005
  seed: 1
  objective: max_index
