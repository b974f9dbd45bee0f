# KUKA KR 16-2, from the KUKA KR 16-2 specification (KUKA Roboter GmbH: dimensions of the arm
# and the axis data). Joint 2 is 675 mm above the mounting face and 260 mm ahead of axis 1, the
# link arm is 680 mm, the arm's axis 4 lies 35 mm below axis 3 and reaches 670 mm to the wrist
# centre, and the mounting flange is 158 mm beyond it. The same lengths are in ROS-Industrial's
# kuka_kr16_support URDF (kr16_2.urdf: joint origins 0.675, 0.26, 0.68, 0.67 / -0.035, flange
# 0.158 m).
#
# Standard DH. B is the mounting-face frame (KUKA's $ROBROOT, the URDF's base_link), z up, x
# forward; the reference point is the flange centre, frame 6 is the URDF's tool0 ($FLANGE).
# At q = 0 the arm is stretched forward horizontally, as at KUKA's A1..A6 = 0 except A2 = 0
# (KUKA's mechanical zero has A2 = -90: link arm vertical). Every joint variable here is KUKA's
# axis angle A1..A6 (= the URDF's q) up to sign:
#   q = [-A1, A2, A3, -A4, A5, -A6]
# The DH joints turn about their frames' +z; KUKA's A1 turns about -z (down) and A4, A6 about the
# arm's -x, so those three change sign (their ranges are symmetric, so the limits read the same);
# theta_3 = q_3 - 90 deg and theta_6 = q_6 + 180 deg come from the offsets below.
#
# Axis ranges of the specification (deg): A1 +-185, A2 -155/+35, A3 -130/+154, A4 +-350,
# A5 +-130, A6 +-350. The URDF's limits are the same to 1e-9 deg (A1 3.22885911619 rad, A2
# -2.70526034059/0.610865238198, A3 -2.26892802759/2.68780704807, A4 and A6 6.10865238198,
# A5 2.26892802759): no joint differs.
name: KUKA KR 16-2 (specification)
units: {length: mm, angle: deg}
convention: standard_dh
joints:
  - {a: 260, alpha: -90, d: 675, offset: 0,   min: -185, max: 185}
  - {a: 680, alpha: 0,   d: 0,   offset: 0,   min: -155, max: 35}
  - {a: -35, alpha: -90, d: 0,   offset: -90, min: -130, max: 154}
  - {a: 0,   alpha: 90,  d: 670, offset: 0,   min: -350, max: 350}
  - {a: 0,   alpha: -90, d: 0,   offset: 0,   min: -130, max: 130}
  - {a: 0,   alpha: 0,   d: 158, offset: 180, min: -350, max: 350}
# DH frame 6 is already the flange F (ISO 9787, z out of the face) and the URDF's tool0.
flange: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
# Collision capsules (`links`, one per moving link, for the execution check's arm collisions):
# link i runs from joint i's origin to joint i + 1's (the last to the flange F), a sphere where
# they coincide. A capsule is a coarse stand-in for a cast link whose cross-section varies along
# it: for an exact arm, give the robot as its URDF, whose collision meshes the check then uses.
# Radii from ROS-Industrial's collision meshes (kr16_2.urdf in ../shared/data/robots), posed at the
# same joint values as this table, at 200 random joint vectors within the limits: each vertex of
# link k's mesh goes to the nearer of segments k and k - 1; radius i is the median distance from
# segment i of the vertices it got whose nearest point on it is not an end (the link's typical
# cross-section), rounded up to 5 mm. Motor housings, covers and the turret's base stand out to
# the largest distance (mm): 402, 410, 410, 153, 153, 39. So the capsules are not conservative: a
# clearance finer than that difference needs the URDF.
links:
  - {radius: 265}
  - {radius: 155}
  - {radius: 410}
  - {radius: 80}
  - {radius: 135}
  - {radius: 40}
