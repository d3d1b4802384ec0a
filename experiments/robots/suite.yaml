# The navigator settings the benchmark suites (BARN, MRPB, the dynamic worlds) share, over the
# evaluation's DWA preset (classic or improved). Each suite's robot file starts from this one
# (`base: suite`). The files are compiled into the library (experiments::robot_preset); an
# evaluation's ablation and --dwa-set / --navigator-set go over them.
dwa:
  robot: {accel: 1.0, omega_max: 1.5, alpha: 3.0}  # [m/s^2], [rad/s], [rad/s^2]
  # The window sampled at 0.05 m/s x 0.1 rad/s over 2 s.
  v_res: 0.05
  omega_res: 0.1
  predict_time: 2.0
  clearance_cap: 1.0
  # Twice the MATLAB weight: following the sub-goal matters more than clearance on these
  # narrow paths (BARN 95.0% -> 97.3%).
  heading_weight: 0.1
navigator:
  sensor_range: 6.0  # BARN's Jackal laser reaches 30 m; 6 m with line of sight
  line_of_sight: true
  # A fixed 1 m sub-goal (the default): the adaptive one (|v| T + 0.5 m) was faster on BARN but
  # reached fewer worlds when it was tried (score 0.218 -> 0.316, 98.3% -> 96.7%; MRPB 15 -> 14
  # of 25, with the DWA of that time; no command reruns that comparison). The dynamic suite
  # turns it on.
  lookahead: 1.0
  deviation: 0.6
