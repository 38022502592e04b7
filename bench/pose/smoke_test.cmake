# Runs waymark_bench_pose --smoke and checks its JSON (invoked by ctest with -DBENCH=...
# -DJSON=...; see CMakeLists.txt).
include(${CMAKE_CURRENT_LIST_DIR}/../common/run_harness_smoke.cmake)
# Accuracy: 2 buckets x (5 methods on apriltag_36h11 + 3 on aruco_6x6_250).
if(NOT cell_count EQUAL 16)
  message(FATAL_ERROR "expected 16 accuracy cells, got ${cell_count}")
endif()
foreach(i RANGE ${last})
  string(JSON method GET "${json}" cells ${i} method)
  string(JSON bucket GET "${json}" cells ${i} bucket)
  string(JSON family GET "${json}" cells ${i} family)
  if(bucket STREQUAL "clean")
    string(JSON found GET "${json}" cells ${i} found)
    string(JSON markers GET "${json}" cells ${i} markers)
    if(NOT found EQUAL markers)
      message(FATAL_ERROR "${method} on ${family} clean: found ${found} of ${markers}")
    endif()
    # Clean renders of 60-120 px: every method's pose within 5 degrees and 3 % of the distance
    # (OpenCV's unrefined corners give about 1 degree and 1 %); a wrong tag frame or corner order
    # gives 90 to 180 degrees.
    string(JSON rotation GET "${json}" cells ${i} rotation_median_deg)
    string(JSON translation GET "${json}" cells ${i} translation_median_pct)
    if(rotation GREATER 5 OR translation GREATER 3)
      message(FATAL_ERROR "${method} on ${family} clean: rotation ${rotation} deg, translation "
                          "${translation} % of the distance: is its pose converted right "
                          "(pose_method.cc)?")
    endif()
  endif()
endforeach()
string(JSON count LENGTH "${json}" ambiguity)
if(NOT count EQUAL 5)
  message(FATAL_ERROR "expected 5 ambiguity cells (one per method), got ${count}")
endif()
# AGV: 5 single-marker and 2 joint methods, each with its distances and its positions; the joint
# poses solved and every marker found on the one clean frontal frame.
string(JSON count LENGTH "${json}" agv)
if(NOT count EQUAL 14)
  message(FATAL_ERROR "expected 14 agv cells (7 methods x 2 measures), got ${count}")
endif()
math(EXPR last_agv "${count} - 1")
foreach(i RANGE ${last_agv})
  string(JSON method GET "${json}" agv ${i} method)
  string(JSON found GET "${json}" agv ${i} frames_all_found)
  if(method MATCHES "joint" AND NOT found EQUAL 1)
    message(FATAL_ERROR "agv: ${method} found all 6 markers in ${found} of 1 frames")
  endif()
endforeach()
string(JSON ratio TYPE "${json}" speed ratio_solve_to_detect_median)
if(NOT ratio STREQUAL "NUMBER")
  message(FATAL_ERROR "no solve/detect ratio in the speed section")
endif()
# ViSP's images (640x480 renders and the photo): 8 families x 3 AprilTag-reading methods + 3 x 2
# OpenCV, an "all read" row per method (5), the photo's 5. Every AprilTag-reading method finds
# every tag, and its pose lies within 2 degrees and 3 % of the distance of ViSP's (the worst
# family, circle49h12, is at 1.1 degrees and 2.8 %): a tag frame turned the wrong way, a wrong
# size or a wrong truth conversion (visp_apriltag.cc) shows as 90 to 180 degrees or tens of %.
string(JSON count LENGTH "${json}" visp)
if(NOT count EQUAL 40)
  message(FATAL_ERROR "expected 40 visp cells, got ${count}")
endif()
math(EXPR last_visp "${count} - 1")
foreach(i RANGE ${last_visp})
  string(JSON method GET "${json}" visp ${i} method)
  string(JSON set GET "${json}" visp ${i} set)
  string(JSON family GET "${json}" visp ${i} family)
  if(method MATCHES "^(waymark|apriltag|apriltag_ippe)$")
    string(JSON found GET "${json}" visp ${i} found)
    string(JSON tags GET "${json}" visp ${i} tags)
    string(JSON rotation GET "${json}" visp ${i} rotation_max_deg)
    string(JSON translation GET "${json}" visp ${i} translation_max_pct)
    if(NOT found EQUAL tags)
      message(FATAL_ERROR "visp ${set} ${family}: ${method} found ${found} of ${tags} tags")
    endif()
    if(rotation GREATER 2 OR translation GREATER 3)
      message(FATAL_ERROR "visp ${set} ${family}: ${method} is ${rotation} deg and "
                          "${translation} % of the distance from ViSP's pose: is the truth "
                          "converted right (bench/common/visp_apriltag.cc)?")
    endif()
  endif()
endforeach()
