# placeholder until the collide experiment file lands
postures:
  q_min: [1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27]
  q_max: [1.06, -0.98, -0.78, -2.30, -2.08, 2.63, -1.70]
