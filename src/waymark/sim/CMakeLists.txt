add_library(waymark_sim INTERFACE)
target_link_libraries(waymark_sim INTERFACE waymark_boards)
install(TARGETS waymark_sim EXPORT waymarkTargets)
