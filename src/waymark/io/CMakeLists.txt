# Filled by the io work: camera files, frame sources, result writers, overlays.
add_library(waymark_io INTERFACE)
target_link_libraries(waymark_io INTERFACE waymark_core)
install(TARGETS waymark_io EXPORT waymarkTargets)
