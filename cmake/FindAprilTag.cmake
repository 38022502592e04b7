# Finds AprilTag 3 (Debian libapriltag-dev), a peer of the marker benchmark. Its pkg-config file
# names only -lapriltag (the headers are included as <apriltag/apriltag.h>), so it serves as a hint
# and the header and library are looked for directly. Gives AprilTag_FOUND, AprilTag_VERSION (from
# pkg-config, when it has one) and the imported target AprilTag::AprilTag, which also links
# apriltag-utils where Debian puts the image helpers (image_u8_destroy and the like).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(PC_AprilTag QUIET apriltag)
endif()
find_path(AprilTag_INCLUDE_DIR apriltag/apriltag.h HINTS ${PC_AprilTag_INCLUDE_DIRS})
find_library(AprilTag_LIBRARY apriltag HINTS ${PC_AprilTag_LIBRARY_DIRS})
find_library(AprilTag_UTILS_LIBRARY apriltag-utils HINTS ${PC_AprilTag_LIBRARY_DIRS})
set(AprilTag_VERSION ${PC_AprilTag_VERSION})

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(AprilTag
  REQUIRED_VARS AprilTag_LIBRARY AprilTag_UTILS_LIBRARY AprilTag_INCLUDE_DIR
  VERSION_VAR AprilTag_VERSION
  REASON_FAILURE_MESSAGE "Debian libapriltag-dev provides it")
mark_as_advanced(AprilTag_INCLUDE_DIR AprilTag_LIBRARY AprilTag_UTILS_LIBRARY)

if(AprilTag_FOUND AND NOT TARGET AprilTag::AprilTag)
  add_library(AprilTag::AprilTag UNKNOWN IMPORTED)
  set_target_properties(AprilTag::AprilTag PROPERTIES
    IMPORTED_LOCATION ${AprilTag_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${AprilTag_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES ${AprilTag_UTILS_LIBRARY})
endif()
