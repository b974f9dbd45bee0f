# ABB IRB 2400/16, from its product specification (dimension drawing and axis working ranges):
# joint 2 is 615 mm above the base and 100 mm ahead of axis 1, the upper arm is 705 mm, the
# forearm is offset 135 mm and reaches 755 mm to the wrist centre, the flange is 85 mm beyond it.
# Standard DH; at q = 0 the upper arm stands vertical and the forearm points forward (+x), as in
# ABB's calibration position. Axis working ranges: 1 +-180, 2 -100/+110, 3 -60/+65, 4 +-200,
# 5 +-120, 6 +-400 degrees. The reference point is the flange centre (no tool).
# The joint variables are those of ROS-Industrial's irb2400.urdf, joint for joint. DH frame 6
# lies on the flange face with z out of it; the flange F (ISO 9787) is the URDF's tool0, half a
# turn about that z axis from frame 6.
name: ABB IRB 2400/16 (product specification)
units: {length: mm, angle: deg}
convention: standard_dh
joints:
  - {a: 100, alpha: -90, d: 615, offset: 0,   min: -180, max: 180}
  - {a: 705, alpha: 0,   d: 0,   offset: -90, min: -100, max: 110}
  - {a: 135, alpha: -90, d: 0,   offset: 0,   min: -60,  max: 65}
  - {a: 0,   alpha: 90,  d: 755, offset: 0,   min: -200, max: 200}
  - {a: 0,   alpha: -90, d: 0,   offset: 0,   min: -120, max: 120}
  - {a: 0,   alpha: 0,   d: 85,  offset: 0,   min: -400, max: 400}
flange: {xyz: [0, 0, 0], rpy: [0, 0, 180]}
# Collision capsules (`links`, one per moving link, for the execution check's arm collisions):
# link i runs from joint i's origin to joint i + 1's (the last to the flange F), a sphere where
# they coincide. A capsule is a coarse stand-in for a cast link whose cross-section varies along
# it: for an exact arm, give the robot as its URDF, whose collision meshes the check then uses.
# Radii from ROS-Industrial's collision meshes (irb2400.urdf in ../shared/data/robots), posed at the
# same joint values as this table, at 200 random joint vectors within the limits: each vertex of
# link k's mesh goes to the nearer of segments k and k - 1; radius i is the median distance from
# segment i of the vertices it got whose nearest point on it is not an end (the link's typical
# cross-section), rounded up to 5 mm. Motor housings, covers and the turret's base stand out to
# the largest distance (mm): 465, 274, 276, 100, 64, 32. So the capsules are not conservative: a
# clearance finer than that difference needs the URDF.
links:
  - {radius: 295}
  - {radius: 150}
  - {radius: 255}
  - {radius: 85}
  - {radius: 65}
  - {radius: 35}
