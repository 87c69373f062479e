postures:
  short: [1.81, -1.76, -0.75]
