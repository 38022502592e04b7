# Three square markers of three families on a desk, seen by a 640x480 camera: an AprilTag
# 36h11 (id 7, 80 mm), an ArUco 6x6 (id 42, 60 mm) and an AprilTag tagStandard41h12 (id 100,
# 90 mm: the printed square includes the data ring outside its black border), with uneven light,
# slight blur and noise, in two frames. Render and detect all three in one pass with:
#   waymark render examples/scenes/markers_desk.yaml -o /tmp/desk
#   waymark detect --family apriltag_36h11 --family aruco_6x6_250 --family apriltag_41h12 /tmp/desk
camera:
  fx: 560
  fy: 560
  cx: 319.5
  cy: 239.5
  width: 640
  height: 480
  distortion: [-0.05, 0.01, 0, 0, 0]
targets:
  - name: tag36h11_7
    spec: marker:apriltag_36h11:7:80mm
    pose:
      translation_m: [-0.16, -0.02, 0.7]
      rpy_deg: [200, -15, 5]
  - name: aruco6x6_42
    spec: marker:aruco_6x6_250:42:60mm
    pose:
      translation_m: [0.0, 0.06, 0.6]
      rpy_deg: [150, 0, -10]
  - name: tag41h12_100
    spec: marker:apriltag_41h12:100:90mm
    pose:
      translation_m: [0.17, -0.04, 0.75]
      rpy_deg: [185, 30, 20]
background:
  kind: texture
  grey: 120
  seed: 5
lighting:
  gain: 0.9
  offset_grey: 8
  gradient: [0.3, 0.1]
  contrast: 0.8
blur:
  gaussian_sigma_px: 0.5
noise_sigma_grey: 2.0
seed: 3
frames:
  - {}
  - poses:
      tag36h11_7: {translation_m: [-0.14, 0.0, 0.9], rpy_deg: [180, -40, 0]}
      aruco6x6_42: {translation_m: [0.02, 0.08, 0.8], rpy_deg: [140, 10, 30]}
      tag41h12_100: {translation_m: [0.2, -0.05, 1.0], rpy_deg: [170, 45, -60]}
