waymark_add_module(boards
  SOURCES checkerboard.cc checkerboard_centre.cc target_spec.cc
  DEPENDS waymark_core)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(boards checkerboard_test.cc)
  waymark_add_test(boards checkerboard_centre_test.cc)
endif()
