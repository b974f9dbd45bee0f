# Your first cell: a Motoman MH12 welding a 300 mm seam across a plate on a table (docs/tutorial.md).
units: {length: m, angle: deg}
robot:
  model: ../../models/motoman_mh12.yaml
  base: {xyz: [0, 0, 0]}
  tool: {xyz: [0, 0, 0.3]}
workpiece:
  mesh: plate.obj
  paths: [{file: seam.csv}]
  pose: {xyz: [1.0, 0, 0.45]}
  support: table
  bounds: {x: [0.5, 1.5], y: [-0.5, 0.5], yaw: [-90, 90]}
obstacles:
  - {name: table, box: [1.0, 1.0, 0.05], pose: {xyz: [1.0, 0, 0.425]}}
process: {tool_axis: [0, 0, -1], tilt: 15}
placement: {vary: workpiece}
