# Modules in docs/ARCHITECTURE.md's layering order: each links only the ones above it. print (pages of
# markers and boards, their layout on paper and the SVG/PDF/PNG writers) comes after boards: it
# moved out of markers, boards and io so that markers, detect and boards link no io (files, video,
# YAML); a target's own image (core/target_print.h: print_marker, print_charuco_board,
# Checkerboard::print), which the renderer textures planes with, stays with the target.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(markers)
add_subdirectory(detect)
add_subdirectory(boards)
add_subdirectory(print)
add_subdirectory(sim)
add_subdirectory(pose)
add_subdirectory(calib)
add_subdirectory(maps)
add_subdirectory(localize)

# The umbrella target users link: find_package(waymark) gives waymark::waymark.
add_library(waymark_all INTERFACE)
add_library(waymark::waymark ALIAS waymark_all)
set_target_properties(waymark_all PROPERTIES EXPORT_NAME waymark)
target_link_libraries(waymark_all INTERFACE waymark_core waymark_io waymark_markers waymark_detect
                                            waymark_boards waymark_print waymark_sim waymark_pose
                                            waymark_calib waymark_maps waymark_localize)
install(TARGETS waymark_all EXPORT waymarkTargets)
# <waymark/waymark.h>: every module's public headers in one include.
install(FILES waymark.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/waymark)
