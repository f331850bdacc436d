# A user's surveyed layout for params_check.test: four anchors, none named like the paper's.
anchors:
  B0: [0.0, 0.0, 0.3]
  B1: [12.0, 0.0, 2.0]
  B2: [12.0, 9.0, 0.3]
  B3: [0.0, 9.0, 2.0]
