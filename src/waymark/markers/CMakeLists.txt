# The generated family tables (tables/README.md) list themselves in tables/tables.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/tables/tables.cmake)
waymark_add_module(markers
  SOURCES code_lookup.cc family.cc foreign_codes.cc internal/hamming_index.cc internal/turned_codes.cc marker_geometry.cc marker_print.cc marker_sheet.cc
          marker_spec.cc
          ${WAYMARK_MARKER_TABLE_SOURCES}
  DEPENDS waymark_core waymark_io opencv_core)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(markers family_test.cc)
  waymark_add_test(markers code_lookup_test.cc)
  waymark_add_test(markers internal/hamming_index_test.cc)
  waymark_add_test(markers foreign_codes_test.cc)
  waymark_add_test(markers marker_print_test.cc DEPENDS opencv_imgproc)
  waymark_add_test(markers marker_spec_test.cc)
  waymark_add_test(markers marker_sheet_test.cc DEPENDS opencv_aruco)
  # Peers, in the comparison test only (DESIGN.md): OpenCV's aruco module (Debian
  # libopencv-contrib-dev) and AprilTag 3 (libapriltag-dev; Debian puts image_u8_destroy in
  # apriltag-utils). Without them the test is off and everything else builds as before.
  find_package(OpenCV QUIET OPTIONAL_COMPONENTS aruco)
  find_package(apriltag 3 CONFIG QUIET)
  if(OpenCV_aruco_FOUND AND apriltag_FOUND)
    waymark_add_test(markers family_peer_tables_test.cc
                     DEPENDS opencv_aruco apriltag::apriltag apriltag::apriltag-utils)
  else()
    message(STATUS "markers/family_peer_tables_test is off: it needs OpenCV's aruco module "
                   "(libopencv-contrib-dev) and AprilTag 3 (libapriltag-dev)")
  endif()
  # The committed tables must be exactly what the generator writes from data/dictionaries: fails
  # when a table is edited by hand or a dictionary changes without regenerating.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME markers/generate_tables
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tables/generate_tables.py
                     --check)
  else()
    message(STATUS "markers/generate_tables is off: no Python 3 interpreter found")
  endif()
endif()
