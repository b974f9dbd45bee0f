convention: standard_dh
joints:
  - {a: 0, alpha: 90, d: 0.3, min: -170, max: 170}
  - {a: 0.4, alpha: 0, d: 0, offset: -90, min: -90, max: 150}
links: [{radius: 0.1}, {radius: 0.08}]
tool: {xyz: [0, 0, 0.1]}
