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
endif()
