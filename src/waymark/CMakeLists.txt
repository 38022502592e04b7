# Modules in DESIGN.md's layering order: each links only the ones above it.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(markers)
add_subdirectory(detect)
add_subdirectory(boards)
add_subdirectory(sim)
add_subdirectory(pose)
add_subdirectory(calib)
add_subdirectory(localize)

# The umbrella target users link: find_package(waymark) gives waymark::waymark.
add_library(waymark_all INTERFACE)
add_library(waymark::waymark ALIAS waymark_all)
set_target_properties(waymark_all PROPERTIES EXPORT_NAME waymark)
target_link_libraries(waymark_all INTERFACE waymark_core waymark_io waymark_markers waymark_detect
                                            waymark_boards
                                            waymark_sim waymark_pose waymark_calib waymark_localize)
install(TARGETS waymark_all EXPORT waymarkTargets)
