# Welding the seams of a bracket on a fixture table with a Motoman MH12 (the paper's arm).
# The robot's base frame B is DH frame 0, at the height of joint 2: 0.45 m above the floor.
units: {length: m, angle: deg}
robot:
  model: ../../models/motoman_mh12.yaml
  base: {xyz: [0, 0, 0.45], rpy: [0, 0, 0]}
  # A straight MIG torch: the TCP (the wire's stick-out point) 350 mm out of the flange along
  # its z axis; the torch body (torch.stl, in F) a neck tapering from 30 mm radius at the flange
  # to the 9 mm nozzle, whose tip stands 15 mm short of the TCP. The last 5 mm of the tool may
  # touch the part.
  tool:
    xyz: [0, 0, 0.35]
    rpy: [0, 0, 0]
    contact: 5
    shape: {mesh: torch.stl}
  footprint: {cylinder: {radius: 0.3, height: 0.45}, xyz: [0, 0, -0.225]}
# The torch's TCP sweeps a larger region than the wrist centre: 8,000,000 samples fill its
# 20 mm cells (hpa's coverage check).
hpa: {threshold: 0.5, samples: 8000000, cell: 0.02, lists: 100, seed: 1}
workpiece:
  mesh: part.obj
  paths:
    - {file: part.obj}
    - {file: seams.dxf}
    - {file: bead.csv}
  pose: {xyz: [1.0, 0.1, 0.325], rpy: [0, 0, 30]}
  # The bracket stands on the table: its z follows from the table's top, its footprint stays
  # 10 mm inside the table's edge while it slides and turns.
  support: table
  support_inset: 0.01
  bounds: {x: [0.6, 1.45], y: [-0.3, 0.3], yaw: [-180, 180]}
obstacles:
  - {name: table, box: [1.2, 0.8, 0.05], pose: {xyz: [1.0, 0, 0.3]}}
  - {name: fence, box: [0.05, 2.0, 1.8], pose: {xyz: [1.9, 0, 0.9]}}
# The torch at the fillets: along the mean of the two faces' normals at each seam (`normal`),
# pushed 10 deg towards the travel direction, and free to lean 15 deg from that.
process: {tool_axis: normal, travel_angle: 10, tilt: 15}
placement:
  vary: workpiece
  margin: 0.02
  clearance: 0.005
  # No objective: with a process it is the executed worst index (max_index), the margin a
  # constraint.
