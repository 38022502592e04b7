# OpenCV's tutorial ChArUco board (5x7 squares of 40 mm, aruco_6x6_250 markers of 20 mm) seen by
# the camera of markers_desk.yaml: whole in the first frame, partly out of view in the second.
# Render it and get the board's pose with:
#   waymark render examples/scenes/charuco_desk.yaml -o /tmp/charuco
#   waymark pose --camera examples/scenes/markers_desk_camera.yml \
#       --target charuco:5x7:40mm:20mm:aruco_6x6_250 /tmp/charuco
camera: {fx: 560, fy: 560, cx: 319.5, cy: 239.5, width: 640, height: 480,
         distortion: [-0.05, 0.01, 0, 0, 0]}
targets:
  - name: board
    spec: charuco:5x7:40mm:20mm:aruco_6x6_250
    pose: {translation_m: [0.0, 0.0, 0.6], rpy_deg: [190, 10, 5]}
background: {kind: texture, grey: 120, seed: 5}
noise_sigma_grey: 1.0
seed: 3
frames:
  - {}
  - poses:
      board: {translation_m: [0.3, 0.0, 0.6], rpy_deg: [170, -15, 20]}
