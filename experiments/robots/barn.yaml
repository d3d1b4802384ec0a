# BARN's Clearpath Jackal (Perille et al. 2020) on the suites' settings.
base: suite
dwa:
  robot:
    radius: 0.225  # with the 0.075 m cylinders: the data's 2-cell (0.30 m) c-space
    v_max: 1.0
    v_min: -0.3  # the Jackal reverses: the way out of a dead end the sensor showed late
  d_safe: 0.1
navigator:
  inflation: 0.3
  square_inflation: true  # the data's c-space: a 5 x 5 window
  goal_tolerance: 1.0     # BARN: success within 1 m
  stall_time: 6.0
