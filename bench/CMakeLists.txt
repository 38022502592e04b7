# Benchmarks against the peers. Each harness measures accuracy and speed on the same generated
# problems and writes a readable report plus JSON (see bench/README.md). The peers are found by
# the top-level CMakeLists (cmake/Find<peer>.cmake); a harness whose peers are missing is left out.
waymark_peers_found(checkerboard_peers "bench/checkerboard" Mrgingham)
waymark_peers_found(marker_peers "bench/markers" AprilTag OpenCVAruco)
waymark_peers_found(board_peers "bench/boards" OpenCVAruco)

if(checkerboard_peers OR marker_peers OR board_peers)
  add_subdirectory(common)
endif()
if(checkerboard_peers)
  add_subdirectory(checkerboard)
endif()
if(marker_peers)
  add_subdirectory(markers)
  add_subdirectory(pose)
endif()
if(board_peers)
  add_subdirectory(boards)
endif()
