# Yaskawa Motoman MH12, exactly as Table 1 of "A Methodology to Determine the High Performance
# Area of 6R Industrial Robot" (modified DH, Craig: a_{i-1}, alpha_{i-1}, d_i, theta_i).
# Base frame B is DH frame 0 (at the height of joint 2: the paper sets d1 = 0); no tool, so the
# reference point is the wrist centre.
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
