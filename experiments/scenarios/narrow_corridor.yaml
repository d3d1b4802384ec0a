# A corridor 1.2 m wide and 8 m long between two rooms: the robot (0.6 m across) must enter
# it straight and keep to its middle.
name: narrow_corridor
map: ../maps/narrow_corridor.txt
resolution: 0.2
cell_shape: square
start: [2.0, 4.5, 0.0]
goal: [18.0, 1.5]
time_limit: 120
dwa: {preset: improved}
