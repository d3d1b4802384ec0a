# The paper's dynamic run on the standard map (Figures 8 and 10): unknown static cells (gray)
# on the planned path, two horizontal and two vertical movers (red boxes of one cell) crossing
# it, among them the paper's (18,40)<->(10,40) and (20,11)<->(20,29) (cell centres here).
name: standard_dynamic
map: ../maps/standard.txt
resolution: 1.0
cell_shape: square
start: [2.5, 47.5, -0.785]
goal: [47.5, 2.5]
time_limit: 600
d_safe: 0.5
seed: 1
dwa: {preset: paper, robot: {radius: 0.3}}
# follow_distance [ours]: the robot keeps 2.5 m behind a mover moving away on its line (it needs
# 5 s to turn off the line; chosen on the phase draws of seeds 1-4, README).
navigator: {inflation: 1.0, sensor_range: 5, line_of_sight: true, follow_distance: 2.5}
unknown:
  cells: [[34, 13], [35, 13]]
  rects: [[15, 36, 16, 37], [20, 22, 21, 22]]
movers:
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[18.5, 40.5], [10.5, 40.5]]}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[20.5, 11.5], [20.5, 29.5]]}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.25, waypoints: [[43.5, 4.5], [48.5, 4.5]]}
  - {shape: box, half_extent: [0.5, 0.5], speed: 0.2, waypoints: [[30.5, 24.5], [30.5, 12.5]]}
