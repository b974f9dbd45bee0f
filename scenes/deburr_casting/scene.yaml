# Deburring a casting held on a fixture stand with a Motoman MH12. The casting stays where it is;
# the robot base is what moves (x, y, yaw on the floor). The given base pose stands inside the
# column: the search must move it out, as little as it can (min_displacement).
units: {length: m, angle: deg}
robot:
  model: ../../models/motoman_mh12.yaml
  base: {xyz: [0.3, 0.35, 0.45], rpy: [0, 0, 0]}
  footprint: {cylinder: {radius: 0.3, height: 0.45}, xyz: [0, 0, -0.225]}
  bounds: {x: [-0.6, 0.6], y: [-0.9, 0.9], yaw: [-180, 180]}
hpa: {threshold: 0.5, samples: 2000000, cell: 0.01, lists: 100, seed: 1}
workpiece:
  mesh: casting.obj
  paths:
    - {file: casting.obj}
    - {file: flange_edge.csv}
  pose: {xyz: [1.1, 0, 0.8], rpy: [0, 0, 0]}
obstacles:
  - {name: fixture_stand, box: [0.5, 0.4, 0.78], pose: {xyz: [1.1, 0, 0.39]}}
  - {name: column, cylinder: {radius: 0.15, height: 2.5}, pose: {xyz: [0.3, 0.35, 1.25]}}
placement:
  vary: base
  margin: 0.03
  clearance: 0.01
  objective: min_displacement
  seed: 1
