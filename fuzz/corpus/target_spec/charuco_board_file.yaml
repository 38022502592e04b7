# OpenCV's tutorial ChArUco board: 5 x 7 squares of 40 mm with aruco_6x6_250 markers of 20 mm,
# as cv::aruco::CharucoBoard::create(5, 7, 0.04, 0.02, DICT_6X6_250) makes it; the same board as
# the spec charuco:5x7:40mm:20mm:aruco_6x6_250. README.md beside this file gives the schema.
type: charuco
cols: 5
rows: 7
square_m: 0.04
marker_m: 0.02
family: aruco_6x6_250
