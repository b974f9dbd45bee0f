# The glue panel (scenes/glue_panel) with a wide cone: the nozzle within 50 deg of the panel's
# normal (a spray gun's fan), min_index 0.6: the orientation search spans the cone.
units: {length: m, angle: deg}
robot:
  model: ../../../models/abb_irb2400.yaml
  base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  # A dispensing nozzle: the TCP at its tip, 250 mm out of the flange; the nozzle body a 40 mm
  # cylinder to 20 mm short of the tip, whose last 5 mm may touch the panel.
  tool:
    xyz: [0, 0, 0.25]
    contact: 5
    shape: {cylinder: {radius: 0.02, height: 0.23}, xyz: [0, 0, 0.115]}
  footprint: {cylinder: {radius: 0.35, height: 0.6}, xyz: [0, 0, 0.3]}
hpa: {threshold: 0.5, samples: 8000000, cell: 0.02, lists: 100, seed: 1}
workpiece:
  mesh: ../../../scenes/glue_panel/panel.stl
  paths:
    - {file: ../../../scenes/glue_panel/bead.dxf}
  pose: {xyz: [1.2, 0.3, 0.745], rpy: [0, 0, 0]}
  # The panel lies on the work table, 10 mm inside its edge.
  support: table
  support_inset: 0.01
  bounds: {x: [0.6, 1.5], y: [-0.6, 0.6], yaw: [-90, 90]}
obstacles:
  - {name: table, box: [1.2, 1.4, 0.05], pose: {xyz: [1.05, 0, 0.72]}}
  - {name: conveyor, box: [0.6, 3.0, 0.85], pose: {xyz: [1.95, 0, 0.425]}}
process: {tool_axis: normal, tilt: 50, min_index: 0.6}
placement:
  vary: workpiece
  margin: 0.02
  clearance: 0.005
  objective: max_index
  seed: 1
