markers:
  - {family: apriltag_41h12, id: 0, border_side_m: 0.05,
     map_from_marker: {translation_m: [0, 1.2, 0.3], quaternion_wxyz: [0.7071, 0.7071, 0, 0]},
     metadata: {station: dock A, bay: "7"}}
  - {family: aruco_6x6_250, id: 42, side_m: 0.1,
     map_from_marker: {translation_m: [2, 0, 0], quaternion_wxyz: [1, 0, 0, 0]}}
