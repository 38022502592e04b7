# A grid board of six apriltag_36h11 markers of 50 mm, 3 across and 2 down with 20 mm of white
# between them: the same board as the spec grid:3x2:50mm:20mm:apriltag_36h11. It fits A4 in
# landscape: `waymark print --target examples/boards/a4_grid.yaml -o grid.pdf --page a4`.
# README.md beside this file gives the schema.
type: grid
cols: 3
rows: 2
marker_m: 0.05
gap_m: 0.02
family: apriltag_36h11
