# A Motoman MH12 sealing a 0.4 m seam on the underside of a beam 1.9 m above the floor, the nozzle
# pointing up within 10 deg. The base may stand on a pedestal up to 1 m high (robot.bounds.z),
# and move 0.3 m about its given pose: from the floor the wrist cannot hold the nozzle up there.
units: {length: m, angle: deg}
robot:
  model: ../../../models/motoman_mh12.yaml
  base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  tool:
    xyz: [0, 0, 0.2]
    contact: 5
    shape: {cylinder: {radius: 0.02, height: 0.18}, xyz: [0, 0, 0.09]}
  footprint: {cylinder: {radius: 0.3, height: 0.2}, xyz: [0, 0, -0.1]}
  bounds: {x: [-0.3, 0.3], y: [-0.3, 0.3], z: [0, 1.0]}
hpa: {threshold: 0.5, samples: 8000000, cell: 0.02, lists: 100, seed: 1}
workpiece:
  paths:
    - {file: seam.csv}
  pose: {xyz: [1.0, -0.2, 1.9], rpy: [0, 0, 0]}
obstacles:
  - {name: beam, box: [0.2, 2.0, 0.2], pose: {xyz: [1.0, 0, 2.01]}}
process: {tool_axis: [0, 0, 1], tilt: 10}
placement: {vary: base, margin: 0.02, clearance: 0.005, objective: max_index, seed: 1}
