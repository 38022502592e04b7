# A 9x6 checkerboard (25 mm squares) seen by a 640x480 camera with mild barrel distortion,
# over a cluttered background, in three frames: head-on, tilted and nearer, turned and further.
# Render it with:  waymark render examples/scenes/checkerboard_walk.yaml -o /tmp/walk
camera:
  fx: 520
  fy: 520
  cx: 319.5
  cy: 239.5
  width: 640
  height: 480
  distortion: [-0.12, 0.03, 0, 0, 0]
targets:
  - name: board
    spec: checkerboard:9x6:25mm
    pose:
      translation_m: [0.0, 0.0, 0.55]
      rpy_deg: [180, 0, 0]   # facing the camera, printed side up
background:
  kind: texture
  grey: 120
  seed: 3
lighting:
  gain: 0.95
  offset_grey: 5
  gradient: [0.25, -0.1]
  contrast: 0.85
  specular:
    centre_px: [400, 180]
    radius_px: 35
    peak_grey: 120
blur:
  gaussian_sigma_px: 0.6
noise_sigma_grey: 2.0
occluders:
  - circle: {centre_px: [90, 400], radius_px: 40}
    grey: 60
jpeg_quality: 0
seed: 11
frames:
  - {}
  - poses:
      board: {translation_m: [0.03, -0.01, 0.45], rpy_deg: [160, 15, 5]}
  - poses:
      board: {translation_m: [-0.05, 0.02, 0.7], rpy_deg: [195, -20, -12]}
