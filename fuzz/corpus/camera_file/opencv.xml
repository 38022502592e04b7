<?xml version="1.0"?>
<opencv_storage>
<image_width>1280</image_width>
<image_height>720</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    8.1225000000000000e+02 0. 6.4175000000000000e+02 0.
    8.0950000000000000e+02 3.5912500000000000e+02 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>8</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    4.0999999999999998e-01 -1.2000000000000000e-01
    1.2999999999999999e-03 -2.0999999999999999e-03
    1.7000000000000001e-02 3.5999999999999999e-01
    -4.3999999999999997e-02 9.1000000000000004e-03</data></distortion_coefficients>
</opencv_storage>
