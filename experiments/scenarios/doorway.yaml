# A wall across the room with a 1.0 m door near its right end; the goal is straight behind the
# wall, so heading for it leads into the wall, away from the door.
name: doorway
map: ../maps/doorway.txt
resolution: 0.2
cell_shape: square
start: [2.0, 2.0, 1.5708]
goal: [2.0, 10.0]
time_limit: 120
dwa: {preset: improved}
