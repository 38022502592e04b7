camera:
  fx: 150
  fy: 150
  cx: 79.5
  cy: 59.5
  width: 160
  height: 120
targets:
  - name: board
    spec: checkerboard:4x3:20mm
    pose: {translation_m: [0, 0, 0.4], rpy_deg: [180, 0, 0]}
noise_sigma_grey: 1.5
seed: 5
frames:
  - {}
  - poses:
      board: {translation_m: [0.01, 0, 0.45], rvec: [3.0, 0.2, 0]}
