# A KUKA KR 16-2 welding a vertical seam with the torch horizontal, its base to stand in a pocket
# between four floor guards: the footprint (r 0.3 m) has 40 mm of play each way, so the bases
# that fit (clearance 5 mm) fill a 70 x 70 mm square of the 1 x 1 m bounds: 0.5 % of them.
units: {length: m, angle: deg}
robot:
  model: ../../../models/kuka_kr16_2.yaml
  base: {xyz: [0.3, 0.3, 0], rpy: [0, 0, 0]}
  tool: {xyz: [0, 0, 0.2]}
  footprint: {cylinder: {radius: 0.3, height: 0.4}, xyz: [0, 0, 0.2]}
  bounds: {x: [-0.5, 0.5], y: [-0.5, 0.5]}
hpa: {threshold: 0.5, samples: 4000000, cell: 0.02, seed: 1}
workpiece:
  paths:
    - {file: seam.csv}
  pose: {xyz: [1.4, 0, 0.4], rpy: [0, 0, 0]}
obstacles:
  - {name: guard_n, box: [0.88, 0.1, 0.1], pose: {xyz: [0, 0.39, 0.05]}}
  - {name: guard_s, box: [0.88, 0.1, 0.1], pose: {xyz: [0, -0.39, 0.05]}}
  - {name: guard_e, box: [0.1, 0.68, 0.1], pose: {xyz: [0.39, 0, 0.05]}}
  - {name: guard_w, box: [0.1, 0.68, 0.1], pose: {xyz: [-0.39, 0, 0.05]}}
process: {tool_axis: [1, 0, 0], tilt: 0, min_index: 0.4}
placement: {vary: base, margin: 0.02, clearance: 0.005, objective: max_index, seed: 1}
