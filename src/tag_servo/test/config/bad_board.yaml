# Negative control for params_check.test: two tags with one id.
family: tag36h11
pad_size: 1.0
tags:
  - {id: 0, size: 0.38, x: 0.0, y: 0.25}
  - {id: 0, size: 0.15, x: 0.0, y: -0.30}
