# The paper's standard map (Figure 6), known in full: plan, smooth, track with the paper's DWA.
name: standard_static
map: ../maps/standard.txt
resolution: 1.0
cell_shape: square
start: [2.5, 47.5, -0.785]
goal: [47.5, 2.5]
time_limit: 600
d_safe: 0.5
seed: 1
dwa: {preset: paper, robot: {radius: 0.3}}
navigator: {inflation: 1.0, sensor_range: 5, line_of_sight: true}
