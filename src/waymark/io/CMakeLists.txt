waymark_add_module(io
  SOURCES atomic_file.cc camera_file.cc camera_file_opencv.cc camera_file_ros.cc
          decoder_messages.cc frame_segments.cc frame_source.cc result_writer.cc
          overlay.cc yaml_fields.cc
  DEPENDS waymark_core opencv_imgcodecs opencv_videoio opencv_imgproc yaml-cpp
          nlohmann_json::nlohmann_json)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(io atomic_file_test.cc)
  waymark_add_test(io decoder_messages_test.cc)
  waymark_add_test(io camera_file_test.cc)
  waymark_add_test(io frame_source_test.cc)
  waymark_add_test(io result_writer_test.cc)
  waymark_add_test(io overlay_test.cc)
endif()
