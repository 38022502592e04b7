add_library(waymark_pose INTERFACE)
target_link_libraries(waymark_pose INTERFACE waymark_sim)
install(TARGETS waymark_pose EXPORT waymarkTargets)
