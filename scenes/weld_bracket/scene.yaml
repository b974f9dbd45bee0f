# Welding the seams of a bracket on a fixture table with a Motoman MH12 (the paper's arm).
# The robot's base frame B is DH frame 0, at the height of joint 2: 0.45 m above the floor.
units: {length: m, angle: deg}
robot:
  model: ../../models/motoman_mh12.yaml
  base: {xyz: [0, 0, 0.45], rpy: [0, 0, 0]}
  footprint: {cylinder: {radius: 0.3, height: 0.45}, xyz: [0, 0, -0.225]}
hpa: {threshold: 0.5, samples: 2000000, cell: 0.01, lists: 100, seed: 1}
workpiece:
  mesh: part.obj
  paths:
    - {file: part.obj}
    - {file: seams.dxf}
    - {file: bead.csv}
  pose: {xyz: [1.0, 0.1, 0.35], rpy: [0, 0, 30]}
  bounds: {x: [0.6, 1.45], y: [-0.3, 0.3], z: [0.3, 0.6], yaw: [-180, 180]}
obstacles:
  - {name: table, box: [1.2, 0.8, 0.05], pose: {xyz: [1.0, 0, 0.3]}}
  - {name: fence, box: [0.05, 2.0, 1.8], pose: {xyz: [1.9, 0, 0.9]}}
placement:
  vary: workpiece
  margin: 0.02
  clearance: 0.005
  objective: max_margin
