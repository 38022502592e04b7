# The generated family tables (tables/README.md) list themselves in tables/tables.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/tables/tables.cmake)
waymark_add_module(markers
  SOURCES code_lookup.cc family.cc foreign_codes.cc internal/hamming_index.cc internal/turned_codes.cc
          marker_geometry.cc marker_print.cc marker_spec.cc
          ${WAYMARK_MARKER_TABLE_SOURCES}
  DEPENDS waymark_core opencv_core)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(markers family_test.cc)
  waymark_add_test(markers code_lookup_test.cc)
  waymark_add_test(markers internal/hamming_index_test.cc)
  waymark_add_test(markers foreign_codes_test.cc)
  waymark_add_test(markers marker_print_test.cc DEPENDS opencv_imgproc)
  waymark_add_test(markers marker_spec_test.cc)
  # Every code of every family against the peers' own tables (OpenCV's aruco module, AprilTag 3).
  waymark_add_test(markers family_peer_tables_test.cc PEERS OpenCVAruco AprilTag
                   DEPENDS opencv_aruco AprilTag::AprilTag)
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
