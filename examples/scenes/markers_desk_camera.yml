%YAML:1.0
---
# The camera of markers_desk.yaml as an OpenCV calibration file, for waymark pose on its renders.
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 560., 0., 319.5, 0., 560., 239.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -0.05, 0.01, 0., 0., 0. ]
