# Universal Robots UR5 (CB-series), standard DH parameters as published by Universal Robots
# ("DH parameters for calculations of kinematics and dynamics"); every joint turns +-360 deg.
# Its wrist is not spherical (d5, d6 offset the wrist axes), which exercises the generic
# determinant of the fast kernel. The reference point is the tool flange.
name: Universal Robots UR5 (standard DH, UR data)
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {a: 0,        alpha: 90,  d: 0.089159, offset: 0, min: -360, max: 360}
  - {a: -0.425,   alpha: 0,   d: 0,        offset: 0, min: -360, max: 360}
  - {a: -0.39225, alpha: 0,   d: 0,        offset: 0, min: -360, max: 360}
  - {a: 0,        alpha: 90,  d: 0.10915,  offset: 0, min: -360, max: 360}
  - {a: 0,        alpha: -90, d: 0.09465,  offset: 0, min: -360, max: 360}
  - {a: 0,        alpha: 0,   d: 0.0823,   offset: 0, min: -360, max: 360}
# DH frame 6 lies on the tool flange with z out of it (UR's own DH convention): the flange F.
flange: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
# Collision capsules (`links`, one per moving link, for the execution check's arm collisions):
# link i runs from joint i's origin to joint i + 1's (the last to the flange F), a sphere where
# they coincide. No collision mesh of the UR5 is in ../shared/data/robots: the radii (m) are
# estimates from the outer diameters of UR's joint housings and tubes, not measurements.
links:
  - {radius: 0.075}
  - {radius: 0.065}
  - {radius: 0.06}
  - {radius: 0.05}
  - {radius: 0.05}
  - {radius: 0.045}
