#pragma once
// Segmentation: the quads in an image that may be marker borders, found once for all families.

#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/detect/internal/quad_fit.h>

namespace waymark::internal {

struct QuadCandidate {
  // Corners in full-resolution pixels, clockwise on screen, first corner arbitrary; placed on the
  // dark/light edge (not on the boundary pixel centres).
  Quad corners_px;
  // true: a dark square on light (a classic border's outside edge); false: a light square inside
  // a dark ring (a reversed border's inner edge).
  bool dark_inside = true;
  // true: the dark blob's boundary left its outline through one gap, as where a light occluder
  // cuts a classic border's black ring, and the quad was fitted to the boundary bridged across
  // it. Such a quad is a weaker sign of a marker than a closed boundary, and an occluder over the
  // border leaves the data cells as printed, so the detector accepts no corrected bits on it.
  bool gap_bridged = false;
};

struct QuadSearch {
  int decimation = 1;              // the image given is the full image shrunk by this factor
  int min_contrast_grey = 20;      // threshold.h
  double min_side_px = 8;          // full-resolution pixels
  bool want_dark_inside = true;    // look for outer boundaries of dark blobs
  bool want_light_inside = false;  // look for boundaries of light holes in dark blobs
  bool cut_blob_necks = false;     // MarkerDetectorOptions::cut_blob_necks
};

// The quads of `gray` (the searched, possibly decimated, image), in a deterministic order (that of
// cv::findContours(RETR_CCOMP), which this once used). The dark mask is labelled into blobs
// (blob_segmentation.h); most are rejected from their box, row spans and extreme points alone,
// the rest by size and convexity of their traced boundary, before any line fitting. A dark blob of
// 24 px or more whose boundary is not convex enough, or gives no quad, but leaves its outline
// through one gap of at most an eighth of its length (a light occluder cutting a marker's black
// ring) is fitted again with that detour bridged (QuadCandidate::gap_bridged). With
// cut_blob_necks, a dark blob whose box is 20..320 px each way, a fifth or more of it dark, that
// gives no quad is cut at its necks and its pieces tried (blob_necks.h).
std::vector<QuadCandidate> find_quad_candidates(const cv::Mat& gray, const QuadSearch& search);

}  // namespace waymark::internal
