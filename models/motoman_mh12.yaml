# Yaskawa Motoman MH12, exactly as Table 1 of "A Methodology to Determine the High Performance
# Area of 6R Industrial Robot" (modified DH, Craig: a_{i-1}, alpha_{i-1}, d_i, theta_i).
# Base frame B is DH frame 0 (at the height of joint 2: the paper sets d1 = 0, so B is 450 mm
# above the URDF's base_link). The joint variables are the ROS-Industrial URDF's (mh12.urdf) up
# to joint 2's zero: q2 = q2_URDF - 90 deg.
#
# The flange F (ISO 9787: z out of the flange face) is the URDF's tool0: 100 mm beyond the wrist
# centre. The last DH frame's z axis points back towards the elbow at q5 = 0, so F lies at
# -100 mm along it, turned half a turn about its x axis. The paper's reference point is the
# wrist centre, so the tool leads from F back to it, 100 mm behind the flange face, keeping F's
# axes (the TCP's z points out of the flange, as a tool's does): its translation and the
# flange's cancel exactly, and the paper's HPA is the same to the byte.
name: Motoman MH12 (paper, Table 1)
units: {length: mm, angle: deg}
convention: modified_dh
joints:
  - {a: 0,   alpha: 0,   d: 0,    offset: 0, min: -170, max: 170}
  - {a: 155, alpha: -90, d: 0,    offset: 0, min: -180, max: 65}
  - {a: 614, alpha: 180, d: 0,    offset: 0, min: -85,  max: 150}
  - {a: 200, alpha: -90, d: -640, offset: 0, min: -150, max: 150}
  - {a: 0,   alpha: 90,  d: 0,    offset: 0, min: -135, max: 90}
  - {a: 0,   alpha: -90, d: 0,    offset: 0, min: -210, max: 210}
flange: {xyz: [0, 0, -100], rpy: [180, 0, 0]}
tool: {xyz: [0, 0, -100], rpy: [0, 0, 0]}
# Collision capsules (`links`, one per moving link, for the execution check's arm collisions):
# link i runs from joint i's origin to joint i + 1's (the last to the flange F), a sphere where
# they coincide. A capsule is a coarse stand-in for a cast link whose cross-section varies along
# it: for an exact arm, give the robot as its URDF, whose collision meshes the check then uses.
# Radii from ROS-Industrial's collision meshes (mh12.urdf in ../shared/data/robots), posed at the
# same joint values as this table, at 200 random joint vectors within the limits: each vertex of
# link k's mesh goes to the nearer of segments k and k - 1; radius i is the median distance from
# segment i of the vertices it got whose nearest point on it is not an end (the link's typical
# cross-section), rounded up to 5 mm. Motor housings, covers and the turret's base stand out to
# the largest distance (mm): 323, 274, 276, 106, 122, 53. So the capsules are not conservative: a
# clearance finer than that difference needs the URDF.
links:
  - {radius: 135}
  - {radius: 155}
  - {radius: 165}
  - {radius: 105}
  - {radius: 85}
  - {radius: 55}
