# The goal 5 m straight behind the robot: it must turn on the spot (or on a tight arc) first.
name: goal_behind
map: ../maps/open.txt
resolution: 0.2
cell_shape: square
start: [8.0, 4.0, 0.0]
goal: [3.0, 4.0]
time_limit: 60
dwa: {preset: improved}
