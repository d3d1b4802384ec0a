# The classic U-trap: DWA alone drives into the U and stays (tests/control/dwa_test.cpp);
# the navigator plans round it.
name: u_trap
map: ../maps/u_trap.txt
resolution: 0.5
start: [6.0, 10.0, 0.0]
goal: [17.0, 10.0]
time_limit: 200
dwa: {preset: improved}
