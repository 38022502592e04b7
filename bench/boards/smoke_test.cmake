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
