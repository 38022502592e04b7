# The A4 sheet of examples/maps/a4_six_markers.yaml (six apriltag_36h11 markers of 50 mm) seen
# from 0.42 m by markers_desk_camera.yml's camera, tilted 12 degrees, in two frames: as mapped,
# and with marker 5 slid 20 mm to the right on the sheet, which the map does not know.
# camera_from_map is translation [0.01, -0.005, 0.42], rpy_deg [200, 12, 4]; each marker's
# pose below is camera_from_map * map_from_marker. Render it and locate the camera with:
#   waymark render examples/scenes/a4_map.yaml -o /tmp/a4
#   waymark pose --camera examples/scenes/markers_desk_camera.yml \
#     --target examples/maps/a4_six_markers.yaml /tmp/a4
camera:
  fx: 560
  fy: 560
  cx: 319.5
  cy: 239.5
  width: 640
  height: 480
  distortion: [-0.05, 0.01, 0, 0, 0]
targets:
  - {name: tag0, spec: "marker:apriltag_36h11:0:50mm",
     pose: {translation_m: [-0.10506, -0.08369, 0.41934], rpy_deg: [200, 12, 4]}}
  - {name: tag1, spec: "marker:apriltag_36h11:1:50mm",
     pose: {translation_m: [0.00960, -0.07568, 0.39491], rpy_deg: [200, 12, 4]}}
  - {name: tag2, spec: "marker:apriltag_36h11:2:50mm",
     pose: {translation_m: [0.12425, -0.06766, 0.37048], rpy_deg: [200, 12, 4]}}
  - {name: tag3, spec: "marker:apriltag_36h11:3:50mm",
     pose: {translation_m: [-0.10425, 0.05766, 0.46952], rpy_deg: [200, 12, 4]}}
  - {name: tag4, spec: "marker:apriltag_36h11:4:50mm",
     pose: {translation_m: [0.01040, 0.06568, 0.44509], rpy_deg: [200, 12, 4]}}
  - {name: tag5, spec: "marker:apriltag_36h11:5:50mm",
     pose: {translation_m: [0.12506, 0.07369, 0.42066], rpy_deg: [200, 12, 4]}}
background:
  kind: texture
  grey: 120
  seed: 4
blur:
  gaussian_sigma_px: 0.5
noise_sigma_grey: 2.0
seed: 5
frames:
  - {}
  - poses:
      tag5: {translation_m: [0.14457, 0.07506, 0.41650], rpy_deg: [200, 12, 4]}
