# The robot of the randomized dynamic worlds (`gridnav bench dynamic`, DynaBARN-like): a
# Jackal-sized disc as fast as the fastest movers, on the suites' settings.
base: suite
dwa:
  # Reversing: backing off is the only answer to a mover coming straight on.
  robot: {radius: 0.25, v_max: 1.0, v_min: -0.3}
  d_safe: 0.3
navigator:
  goal_tolerance: 0.5
  # The sub-goal |v| T + 0.5 m ahead: in the open it must stay ahead of the rollouts (measured
  # once with it off: easy 82% -> 94%, medium 46% -> 78%, hard 22% -> 42%).
  adaptive_lookahead: true
improved:
  navigator:
    # The space-time sub-goal (the first 5 s planned against the tracked movers, aimed at the
    # plan's point 5 s ahead, searched every 0.2 s). Chosen on seeds 3-8 of `bench dynamic`
    # (hard: 85.2% -> 95.5% reached, collisions 3.2% -> 2.7%) and held out on seeds 1, 2, 9-12
    # (85.0% -> 95.2%, 3.8% -> 2.8%); the ablation improved-no-spacetime turns it off,
    # classic-spacetime gives it to the classic DWA.
    spacetime: true
