# Deburring a casting held on a fixture stand with a Motoman MH12. The casting stays where it is;
# the robot base is what moves (x, y, yaw on the floor). The given base pose stands inside the
# column: the search must move it out, as little as it can (min_displacement).
units: {length: m, angle: deg}
robot:
  model: ../../models/motoman_mh12.yaml
  base: {xyz: [0.3, 0.35, 0.45], rpy: [0, 0, 0]}
  # A deburring spindle on a holder: the TCP at the burr, 350 mm out of the flange; spindle and
  # holder an 80 mm cylinder to 30 mm short of it, whose last 10 mm (the burr) may touch the
  # casting. (On a 250 mm holder the forearm meets the casting's far edge.)
  tool:
    xyz: [0, 0, 0.35]
    contact: 10
    shape: {cylinder: {radius: 0.04, height: 0.32}, xyz: [0, 0, 0.16]}
  footprint: {cylinder: {radius: 0.3, height: 0.45}, xyz: [0, 0, -0.225]}
  bounds: {x: [-0.6, 0.6], y: [-0.9, 0.9], yaw: [-180, 180]}
hpa: {threshold: 0.5, samples: 8000000, cell: 0.02, lists: 100, seed: 1}
workpiece:
  mesh: casting.obj
  paths:
    - {file: casting.obj}
    - {file: flange_edge.csv}
  pose: {xyz: [1.1, 0, 0.78], rpy: [0, 0, 0]}
  # The casting stands on its fixture stand (vary: base: it stays where it is).
  support: fixture_stand
obstacles:
  - {name: fixture_stand, box: [0.5, 0.4, 0.78], pose: {xyz: [1.1, 0, 0.39]}}
  - {name: column, cylinder: {radius: 0.15, height: 2.5}, pose: {xyz: [0.3, 0.35, 1.25]}}
# The spindle upright over the edges (a side-cutting burr), leaning up to 20 deg; deburring asks
# less of the arm's dexterity than welding: 0.3 of index_max.
process: {tool_axis: [0, 0, -1], tilt: 20, min_index: 0.3}
placement:
  vary: base
  margin: 0.03
  clearance: 0.01
  objective: min_displacement
  seed: 1
