add_executable(waymark_cli
  main.cc
  annotation.cc
  board_run.cc
  calibrate_command.cc
  check_calibration_command.cc
  checkerboard_record.cc
  checkerboard_run.cc
  common_options.cc
  demo_command.cc
  detect_command.cc
  marker_record.cc
  marker_run.cc
  map_build_markers.cc
  map_build_report.cc
  map_command.cc
  map_record.cc
  map_run.cc
  pose_command.cc
  print_command.cc
  render_command.cc)
set_target_properties(waymark_cli PROPERTIES OUTPUT_NAME waymark)
target_compile_definitions(waymark_cli PRIVATE WAYMARK_VERSION="${PROJECT_VERSION}")
target_link_libraries(waymark_cli PRIVATE waymark::waymark CLI11::CLI11 nlohmann_json::nlohmann_json)
waymark_set_compile_options(waymark_cli)
install(TARGETS waymark_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(WAYMARK_BUILD_TESTS)
  # CLI tests run the installed-layout binary and read its output.
  add_executable(test_cli_waymark_cli_test waymark_cli_test.cc)
  target_link_libraries(test_cli_waymark_cli_test PRIVATE waymark::waymark GTest::gtest
                                                          GTest::gtest_main nlohmann_json::nlohmann_json)
  waymark_set_compile_options(test_cli_waymark_cli_test)
  target_compile_definitions(test_cli_waymark_cli_test PRIVATE
    WAYMARK_CLI_PATH="$<TARGET_FILE:waymark_cli>" WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_cli_waymark_cli_test waymark_cli)
  add_test(NAME cli/waymark_cli_test COMMAND test_cli_waymark_cli_test)
endif()
