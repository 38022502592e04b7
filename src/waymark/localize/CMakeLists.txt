waymark_add_module(localize
  SOURCES motion_imm.cc pose_filter.cc pose_noise.cc
  DEPENDS waymark_core)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(localize pose_filter_test.cc)
  waymark_add_test(localize pose_noise_test.cc)
endif()
