# A held-out cell for place's orientation-aware search (tests/apps/cell_test.cc): a 0.2 m line
# drilled with the tool's z axis tipped 37 deg from the part's z about its x (a fixed direction
# in the part, no cone), at 0.6 of index_max. The MH12's TCP is its wrist centre. Where the
# position-only search puts the part deepest in the HPA the wrist cannot hold that axis at that
# index; the capability map's search finds a placement that executes first.
units: {length: m, angle: deg}
robot:
  model: ../../../models/motoman_mh12.yaml
  base: {xyz: [0, 0, 0.45], rpy: [0, 0, 0]}
hpa: {threshold: 0.5, samples: 2000000}
workpiece:
  paths:
    - {file: line.csv}
  pose: {xyz: [1.0, 0.0, 0.6], rpy: [0, 0, 0]}
  bounds: {x: [0.3, 1.6], y: [-1.0, 1.0], z: [0.0, 1.4], yaw: [-180, 180]}
process: {tool_axis: [0, 0.6, 0.8], tilt: 0, min_index: 0.6}
placement: {vary: workpiece, margin: 0.02, clearance: 0.005, objective: max_margin}
