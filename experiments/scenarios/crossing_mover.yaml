# A disc (radius 0.3 m) crossing the robot's straight route at 0.6 m/s, timed to reach the
# crossing point with the robot: it must slow or swerve.
name: crossing_mover
map: ../maps/open.txt
resolution: 0.2
cell_shape: square
start: [1.0, 4.0, 0.0]
goal: [11.0, 4.0]
time_limit: 60
dwa: {preset: improved}
movers:
  - {shape: disc, radius: 0.3, speed: 0.6, waypoints: [[6.0, 0.5], [6.0, 7.5]], phase: 1.0}
