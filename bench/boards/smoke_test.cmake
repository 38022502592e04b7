# Runs waymark_bench_boards --smoke and checks its JSON (invoked by ctest with -DBENCH=...
# -DJSON=...; see CMakeLists.txt).
include(${CMAKE_CURRENT_LIST_DIR}/../common/run_harness_smoke.cmake)
# Corners: waymark and OpenCV's corners taken three ways.
if(NOT cell_count EQUAL 4)
  message(FATAL_ERROR "expected 4 corner cells, got ${cell_count}")
endif()
foreach(i RANGE ${last})
  string(JSON method GET "${json}" cells ${i} method)
  if(method STREQUAL "opencv interpolate")
    # As returned, OpenCV 4.6's corners sit 0.5 px right and down (charuco_methods.h).
    continue()
  endif()
  string(JSON found GET "${json}" cells ${i} found)
  string(JSON in_image GET "${json}" cells ${i} corners_in_image)
  string(JSON median_error GET "${json}" cells ${i} median_error_px)
  # Mild renders: each method finds most corners, each within a fraction of a pixel; a wrong id
  # or a convention off by half a pixel shows as few found or a median error near 0.5 px.
  math(EXPR half "${in_image} / 2")
  if(found LESS half OR median_error GREATER 0.3)
    message(FATAL_ERROR "${method}: ${found} of ${in_image} corners found, median error "
                        "${median_error} px: are its ids and pixels converted right "
                        "(charuco_methods.cc)?")
  endif()
endforeach()
string(JSON count LENGTH "${json}" calibration)
if(NOT count EQUAL 5)
  message(FATAL_ERROR "expected 5 calibration cells (4 methods and the control), got ${count}")
endif()
foreach(i RANGE 4)
  string(JSON method GET "${json}" calibration ${i} method)
  string(JSON fx_error GET "${json}" calibration ${i} fx_mean_abs_error_px)
  # Six views fix the focal length of a 1000 px camera to a few pixels; a wrong board geometry
  # (square or marker side, ids) gives tens of pixels.
  if(fx_error GREATER 10)
    message(FATAL_ERROR "${method}: fx off by ${fx_error} px on the smoke set")
  endif()
endforeach()
# Photos: OpenCV's four ChArUco tutorial photos, the same in every mode.
string(JSON count LENGTH "${json}" photos)
if(NOT count EQUAL 4)
  message(FATAL_ERROR "expected 4 photo rows, got ${count}")
endif()
string(JSON name GET "${json}" photos 0 photo)
string(JSON ours LENGTH "${json}" photos 0 waymark_ids)
string(JSON theirs LENGTH "${json}" photos 0 opencv_ids)
string(JSON only_ours LENGTH "${json}" photos 0 only_waymark_ids)
string(JSON to_opencv GET "${json}" photos 0 waymark_to_opencv_median_px)
string(JSON to_subpix GET "${json}" photos 0 waymark_to_corner_subpix_mean_px)
string(JSON ours_rms GET "${json}" photos 0 homography_rms_waymark_px)
string(JSON theirs_rms GET "${json}" photos 0 homography_rms_opencv_px)
string(JSON side GET "${json}" photos 0 board_check_marker_side_to_board)
string(JSON centre_offset GET "${json}" photos 0 board_check_largest_centre_offset_m)
# On the clean photo OpenCV and waymark find all 24 corners (waymark found 12 while its X-junction
# test held the print's junctions, whose squares do not meet, to the thin-line rule). A board of the wrong squares
# (7x5 instead of 5x7) still finds junctions, but under wrong ids: the homography through them
# then misses by tens of pixels (37.6 px) where the right board leaves 0.16 (waymark) and 0.30
# px (OpenCV). A half-pixel convention slip puts waymark's corners 0.5 px or more from OpenCV's
# and from cornerSubPix's, where the photo gives 0.21 and 0.20 px; the criterion of 0.1 px to
# cornerSubPix is not met on this print (bench/README.md). The markers taken to the board plane
# measure 19.8 mm, 0.99 of the board's 20 mm, and sit within about 1 mm of their layout's
# centres: a wrong marker side in the board (26 mm: 0.76) or a layout off by a square (40 mm)
# shows there.
if(NOT name STREQUAL "choriginal.jpg" OR ours LESS theirs OR theirs LESS 20 OR NOT only_ours EQUAL 0
   OR to_opencv GREATER 0.3 OR to_subpix GREATER 0.25 OR ours_rms GREATER 1
   OR theirs_rms GREATER 1 OR side LESS 0.9 OR side GREATER 1.1
   OR centre_offset GREATER 0.005)
  message(FATAL_ERROR "${name}: waymark ${ours} corners (${only_ours} that OpenCV lacks), OpenCV "
                      "${theirs}; waymark to OpenCV median ${to_opencv} px, to cornerSubPix "
                      "mean ${to_subpix} px; homography RMS waymark ${ours_rms} px, OpenCV "
                      "${theirs_rms} px; markers ${side} of the board's, centres up to ${centre_offset} m "
                      "off: is the tutorial board right (photos.cc)?")
endif()
