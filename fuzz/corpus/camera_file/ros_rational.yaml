image_width: 1280
image_height: 720
camera_name: front
camera_matrix:
  rows: 3
  cols: 3
  data: [812.25, 0, 641.75, 0, 809.5, 359.125, 0, 0, 1]
distortion_model: rational_polynomial
distortion_coefficients:
  rows: 1
  cols: 8
  data: [0.41, -0.12, 0.0013, -0.0021, 0.017, 0.36, -0.044, 0.0091]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [812.25, 0, 641.75, 0, 0, 809.5, 359.125, 0, 0, 0, 1, 0]
