%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!oight: 480
camera_matrix: !!opencv-matrix
   rows: 3
   : 5
   cols: 1
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
