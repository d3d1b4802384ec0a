# MRPB's Pioneer 3-DX (Wen et al. 2021; radius 0.25 m, 0.55 m/s, its params/) on the suites'
# settings.
base: suite
dwa:
  robot: {radius: 0.25, v_max: 0.55, v_min: -0.2}
  d_safe: 0.2
navigator:
  goal_tolerance: 0.3
  stall_time: 8.0
improved:
  dwa:
    # Doors and aisles of a few cells: the clearance term asks no more than the path keeps
    # (6 -> 19 of 25 reached when it came; on BARN's clutter it cost 1% and stays off there).
    clearance_to_path: true
