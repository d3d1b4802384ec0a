# The paper's complex map (Figure 7), known in full: plan, smooth, track with the paper's DWA.
name: complex_static
map: ../maps/complex.txt
resolution: 1.0
cell_shape: square
start: [1.5, 1.5, 0.0]
goal: [47.5, 47.5]
time_limit: 600
d_safe: 0.5
seed: 1
dwa: {preset: paper, robot: {radius: 0.3}}
navigator: {inflation: 1.0, sensor_range: 5, line_of_sight: true}
