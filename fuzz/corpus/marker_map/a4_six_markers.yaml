# Six apriltag_36h11 markers of 50 mm on an A4 sheet in landscape (the AGV-positioning set-up of
# issue 14): 2 rows x 3 columns, centres 117.5 mm apart along the long side and 150 mm along the
# short side. The map frame is the sheet's centre, x along the long side to the right, y up, z out
# of the printed face, so every marker's rotation is the identity. Two named points that are no
# marker come back projected into the image: the sheet's centre and a dock 40 mm below its lower
# edge. examples/maps/README.md gives the schema; examples/scenes/a4_map.yaml renders the sheet.
markers:
  - family: apriltag_36h11
    id: 0
    side_m: 0.05
    map_from_marker: {translation_m: [-0.1175, 0.075, 0], quaternion_wxyz: [1, 0, 0, 0]}
    metadata: {station: sheet A4, corner: top left}
  - family: apriltag_36h11
    id: 1
    side_m: 0.05
    map_from_marker: {translation_m: [0, 0.075, 0], quaternion_wxyz: [1, 0, 0, 0]}
    metadata: {station: sheet A4, corner: top centre}
  - family: apriltag_36h11
    id: 2
    side_m: 0.05
    map_from_marker: {translation_m: [0.1175, 0.075, 0], quaternion_wxyz: [1, 0, 0, 0]}
    metadata: {station: sheet A4, corner: top right}
  - family: apriltag_36h11
    id: 3
    side_m: 0.05
    map_from_marker: {translation_m: [-0.1175, -0.075, 0], quaternion_wxyz: [1, 0, 0, 0]}
    metadata: {station: sheet A4, corner: bottom left}
  - family: apriltag_36h11
    id: 4
    side_m: 0.05
    map_from_marker: {translation_m: [0, -0.075, 0], quaternion_wxyz: [1, 0, 0, 0]}
    metadata: {station: sheet A4, corner: bottom centre}
  - family: apriltag_36h11
    id: 5
    side_m: 0.05
    map_from_marker: {translation_m: [0.1175, -0.075, 0], quaternion_wxyz: [1, 0, 0, 0]}
    metadata: {station: sheet A4, corner: bottom right, bay: "7"}
points:
  - {name: sheet centre, in_map_m: [0, 0, 0]}
  - {name: dock, in_map_m: [0, -0.14, 0]}
