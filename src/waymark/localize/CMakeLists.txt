waymark_add_module(localize
  SOURCES pose_filter.cc
  DEPENDS waymark_core)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(localize pose_filter_test.cc)
endif()
