#pragma once
// Plain-language advice on a calibration: what to change in the next set of views so the result
// is better determined ("tilt the board more", "cover the image corners", "these 3 views are
// blurred"). Each rule looks at one thing a person can change.

#include <string>
#include <vector>

#include <waymark/calib/calibration.h>
#include <waymark/calib/coverage.h>
#include <waymark/core/rigid3.h>

namespace waymark {

// Angle between the board's normal and the camera's optical axis, degrees: 0 when the board
// faces the camera squarely.
double board_tilt_deg(const Rigid3& camera_from_board);

// The advice for `result`, fitted from `views` (the views given to calibrate(), so that
// view_index names them; their blur_px is used when measured), with `coverage` of the views it
// kept. Rules and their thresholds:
//  - views dropped as outliers: named, with what to check;
//  - fewer than 10 views kept: take 15 to 25;
//  - no view tilted more than 25 degrees, or tilts about one image axis only: tilt more, in
//    both directions (the focal length is poorly determined from fronto-parallel views);
//  - image corners without board corners, or under 60 % of the coverage grid reached;
//  - views whose edge blur exceeds both 2 px and 1.5 x the median view's: named as blurred;
//  - an overall RMS above 1 px: check flatness, target spec and model;
//  - a focal length with a standard deviation above 0.5 %, or a principal point above 1 % of
//    the image size: more tilted views.
// When no rule fires the single entry says the views look good.
std::vector<std::string> calibration_advice(const CalibrationResult& result,
                                            const std::vector<CalibrationView>& views,
                                            const CoverageMap& coverage);

}  // namespace waymark
