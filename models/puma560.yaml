# Unimation PUMA 560, standard DH parameters of Armstrong, Khatib and Burdick (1986) as used by
# the Robotics Toolbox (P. Corke, mdl_puma560), which also gives the joint limits below.
# Reference: at qn = [0, 45, 180, 0, 45, 0] deg the Yoshikawa manipulability is 0.078617.
name: Unimation PUMA 560 (standard DH, Robotics Toolbox)
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {a: 0,      alpha: 90,  d: 0,       offset: 0, min: -160, max: 160}
  - {a: 0.4318, alpha: 0,   d: 0,       offset: 0, min: -45,  max: 225}
  - {a: 0.0203, alpha: -90, d: 0.15005, offset: 0, min: -225, max: 45}
  - {a: 0,      alpha: 90,  d: 0.4318,  offset: 0, min: -110, max: 170}
  - {a: 0,      alpha: -90, d: 0,       offset: 0, min: -100, max: 100}
  - {a: 0,      alpha: 0,   d: 0,       offset: 0, min: -266, max: 266}
# The source gives no flange offset (the Toolbox's model ends at the wrist centre): F is DH frame
# 6, z along the approach axis, out of the wrist as ISO 9787 has it, and the reference point.
flange: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
# Collision capsules (`links`, one per moving link, for the execution check's arm collisions):
# link i runs from joint i's origin to joint i + 1's (the last to the flange F), a sphere where
# they coincide (here the wrist: links 4 and 5 are spheres at the wrist centre). No collision
# mesh of the PUMA 560 is in ../shared/data/robots: the radii (m) are estimates of its castings'
# half-widths, not measurements.
links:
  - {radius: 0.12}
  - {radius: 0.1}
  - {radius: 0.08}
  - {radius: 0.06}
  - {radius: 0.06}
  - {radius: 0.04}
