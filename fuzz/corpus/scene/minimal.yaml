units: {length: mm, angle: rad}
robot: {model: ../../models/ur5.yaml}
hpa: {file: ../../models/ur5.yaml, threshold: 0.6}
workpiece:
  paths: [{file: bead.csv}, {file: seams.dxf}]
  pose: {rpy: [0, 0, 3.1]}
obstacles:
  - {mesh: panel.stl, pose: {xyz: [1000, 0, 0]}}
placement: {vary: both, objective: min_displacement}
