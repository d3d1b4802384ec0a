# The paper's simple map (Figure 5), known in full: plan, smooth, track with the paper's DWA.
name: simple_static
map: ../maps/simple.txt
resolution: 1.0
cell_shape: square
start: [2.5, 2.5, 0.785]
goal: [27.5, 27.5]
time_limit: 400
d_safe: 0.5
seed: 1
dwa: {preset: paper, robot: {radius: 0.3}}
navigator: {inflation: 1.0, sensor_range: 5, line_of_sight: true}
