# The simple map with unknown static cells (gray) on the planned path and two horizontal and two
# vertical movers (red boxes of one cell) crossing it.
name: simple_dynamic
map: ../maps/simple.txt
resolution: 1.0
cell_shape: square
start: [2.5, 2.5, 0.785]
goal: [27.5, 27.5]
time_limit: 400
d_safe: 0.5
seed: 1
dwa: {preset: paper, robot: {radius: 0.3}}
# follow_distance [ours]: the robot keeps 2.5 m behind a mover moving away on its line (it needs
# 5 s to turn off the line; chosen on the phase draws of seeds 1-4, README).
navigator: {inflation: 1.0, sensor_range: 5, line_of_sight: true, follow_distance: 2.5}
unknown:
  rects: [[15, 12, 16, 13]]
movers:
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.15, waypoints: [[0.5, 7.5], [4.5, 7.5]]}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[20.5, 17.5], [29.5, 17.5]]}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[10.5, 5.5], [10.5, 18.5]]}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.15, waypoints: [[22.5, 11.5], [22.5, 18.0]]}
