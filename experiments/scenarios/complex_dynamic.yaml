# The paper's dynamic run on the complex map (Figure 9): unknown static cells (gray) that close
# two streets of the planned route, two horizontal and two vertical movers (red boxes of one
# cell) crossing it.
name: complex_dynamic
map: ../maps/complex.txt
resolution: 1.0
cell_shape: square
start: [1.5, 1.5, 0.0]
goal: [47.5, 47.5]
time_limit: 600
d_safe: 0.5
seed: 1
dwa: {preset: paper, robot: {radius: 0.3}}
# follow_distance [ours]: the robot keeps 2.5 m behind a mover moving away on its line (it needs
# 5 s to turn off the line; chosen on the phase draws of seeds 1-4, README).
navigator: {inflation: 1.0, sensor_range: 5, line_of_sight: true, follow_distance: 2.5}
unknown:
  cells: [[21, 9], [28, 25]]
movers:
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[33.5, 33.5], [45.5, 33.5]], phase: 17.5}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[40.5, 45.5], [48.5, 45.5]]}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[9.5, 0.5], [9.5, 9.5]], phase: 10}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[41.5, 40.5], [41.5, 48.5]]}
