# One place that sets the standard, warnings and sanitizers for every waymark target.
function(waymark_set_compile_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(WAYMARK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # A fuzz build runs every target under the same sanitizers, so a fuzzer's finding is reported
  # where the bad access happens, not where it later leads.
  if(WAYMARK_SANITIZE OR WAYMARK_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    # GCC 12 reports false -Wmaybe-uninitialized inside the standard library (std::regex,
    # std::function) when optimising instrumented code, so that one warning is off here only.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
  # Coverage feedback for libFuzzer in the libraries; only the fuzz targets link libFuzzer's
  # main (waymark_add_fuzzer), so the tools and tests of a fuzz build still run as usual.
  if(WAYMARK_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# waymark_add_module(NAME SOURCES ... DEPENDS ...)
# Adds the library waymark_<NAME> (alias waymark::<NAME>) from the module folder. DEPENDS names
# the waymark modules below it (docs/ARCHITECTURE.md's order) and any external targets; nothing else is
# linked, so a module that reaches upward fails to build.
function(waymark_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  set(target waymark_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(waymark::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  waymark_set_compile_options(${target})
  install(TARGETS ${target} EXPORT waymarkTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # The public headers only: internal/ (the module's own stages) and test helpers stay in the
  # source tree, and no public header may include them (.ci/run checks the installed tree).
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/waymark/${name}
    FILES_MATCHING PATTERN "*.h"
    PATTERN "*_test.h" EXCLUDE
    PATTERN "internal" EXCLUDE
    PATTERN "tables" EXCLUDE)
endfunction()

# The peers (docs/ARCHITECTURE.md: other projects' detectors that bench/ and some tests compare against) and
# the Debian package of each; the top-level CMakeLists finds them (cmake/Find<peer>.cmake).
set(WAYMARK_PEER_PACKAGE_AprilTag libapriltag-dev)
set(WAYMARK_PEER_PACKAGE_Mrgingham libmrgingham-dev)
set(WAYMARK_PEER_PACKAGE_OpenCVAruco libopencv-contrib-dev)

# waymark_peers_found(RESULT WHAT PEER...): sets RESULT to whether every PEER was found; when one
# was not, says that WHAT is off and what to install, so a machine without the peers configures.
function(waymark_peers_found result what)
  set(missing)
  foreach(peer ${ARGN})
    if(NOT ${peer}_FOUND)
      list(APPEND missing "${peer} (Debian ${WAYMARK_PEER_PACKAGE_${peer}})")
    endif()
  endforeach()
  if(missing)
    list(JOIN missing ", " names)
    message(STATUS "${what} off: needs ${names}, not found")
    set(${result} FALSE PARENT_SCOPE)
  else()
    set(${result} TRUE PARENT_SCOPE)
  endif()
endfunction()

# waymark_add_test(MODULE FILE [EXHAUSTIVE] [PEERS ...] [DEPENDS ...]): one gtest executable per test file,
# registered as one ctest named module/file (docs/ARCHITECTURE.md, "How the code is written"). One process per file rather than per test
# case: every process pays OpenCV's start-up, which dominates under the sanitizers. EXHAUSTIVE
# labels a test that goes through every code of every family (minutes under the sanitizers,
# which it would only repeat on the paths the other tests take): `ctest -LE exhaustive` skips it.
# PEERS names the peers a test compares against; without them the test is left out.
function(waymark_add_test module file)
  cmake_parse_arguments(ARG "EXHAUSTIVE" "" "PEERS;DEPENDS" ${ARGN})
  get_filename_component(stem ${file} NAME_WE)
  waymark_peers_found(peers_found "Test ${module}/${stem}" ${ARG_PEERS})
  if(NOT peers_found)
    return()
  endif()
  set(target test_${module}_${stem})
  add_executable(${target} ${file})
  target_link_libraries(${target} PRIVATE waymark::${module} ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  waymark_set_compile_options(${target})
  target_compile_definitions(${target} PRIVATE WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${module}/${stem} COMMAND ${target})
  if(ARG_EXHAUSTIVE)
    set_tests_properties(${module}/${stem} PROPERTIES LABELS exhaustive)
  endif()
endfunction()

# waymark_add_fuzzer(NAME DEPENDS ...): the libFuzzer target NAME_fuzz from NAME_fuzz.cc, linked
# with libFuzzer's main and the waymark modules in DEPENDS. fuzz/README.md says how to run it.
function(waymark_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  set(target ${name}_fuzz)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE ${ARG_DEPENDS})
  waymark_set_compile_options(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endfunction()
