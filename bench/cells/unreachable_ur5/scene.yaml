# The UR5 welding cell (bench/cells/ur5_weld_bracket) asking an index of 0.95 of index_max at
# every seam point: no placement executes; place must say not_executable and where.
units: {length: m, angle: deg}
robot:
  model: ../../../models/ur5.yaml
  base: {xyz: [0, 0, 0.3], rpy: [0, 0, 0]}
  # The TCP 150 mm out of the flange along its z axis; the torch body a 12 mm cylinder ending
  # 15 mm short of the TCP.
  tool:
    xyz: [0, 0, 0.15]
    rpy: [0, 0, 0]
    contact: 5
    shape: {cylinder: {radius: 0.012, height: 0.135}, xyz: [0, 0, 0.0675]}
  footprint: {cylinder: {radius: 0.08, height: 0.3}, xyz: [0, 0, -0.15]}
hpa: {threshold: 0.5, samples: 4000000, cell: 0.02, lists: 100, seed: 1}
workpiece:
  mesh: ../../../scenes/weld_bracket/part.obj
  paths:
    - {file: ../../../scenes/weld_bracket/part.obj}
    - {file: ../../../scenes/weld_bracket/seams.dxf}
    - {file: ../../../scenes/weld_bracket/bead.csv}
  pose: {xyz: [0.45, 0.05, 0.325], rpy: [0, 0, 30]}
  support: table
  support_inset: 0.01
  bounds: {x: [0.3, 0.7], y: [-0.3, 0.3], yaw: [-180, 180]}
obstacles:
  - {name: table, box: [0.7, 0.8, 0.05], pose: {xyz: [0.5, 0, 0.3]}}
  - {name: fence, box: [0.05, 2.0, 1.8], pose: {xyz: [1.2, 0, 0.9]}}
# As the welding cell: the torch along the fillets, 10 deg towards the travel, 15 deg of lean.
process: {tool_axis: normal, travel_angle: 10, tilt: 15, min_index: 0.95}
placement:
  vary: workpiece
  margin: 0.02
  clearance: 0.005
  objective: max_margin
