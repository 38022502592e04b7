# libFuzzer targets, one per input a user can hand waymark (README.md beside this file). Built
# only with WAYMARK_FUZZ, which instruments the libraries (cmake/WaymarkHelpers.cmake).
waymark_add_fuzzer(target_spec DEPENDS waymark_sim)
waymark_add_fuzzer(camera_file DEPENDS waymark_io)
waymark_add_fuzzer(scene_file DEPENDS waymark_sim)
waymark_add_fuzzer(marker_map DEPENDS waymark_maps)
waymark_add_fuzzer(marker_detector DEPENDS waymark_detect)
waymark_add_fuzzer(checkerboard_detector DEPENDS waymark_boards)
waymark_add_fuzzer(image_file DEPENDS waymark_io)

# `cmake --build B --target fuzzers` builds them all and nothing else.
add_custom_target(fuzzers DEPENDS target_spec_fuzz camera_file_fuzz scene_file_fuzz marker_map_fuzz
                                  marker_detector_fuzz checkerboard_detector_fuzz image_file_fuzz)
