#pragma once
// The square-marker detector: finds every marker of the configured families in a grayscale image
// in one pass (the image is thresholded, segmented and fitted with quads once; each quad is
// sampled once per distinct cell layout and looked up in every family of that layout).
//
// Corners. A detection's corners are the corners of the marker's printed square (family.h: the
// outer edge of its outermost cells, quiet zone excluded), ordered top-left, top-right,
// bottom-right, bottom-left as printed, in pixels ((0,0) = centre of the top-left pixel). They
// are the image of marker_corners_in_marker(side) (marker_geometry.h), so a pose needs only the
// marker size, for every family. For reversed-border families (apriltag_41h12 ...) the detector
// sees the inner border square and maps it out through the quad's homography.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <waymark/core/image_view.h>
#include <waymark/markers/family.h>

namespace waymark {

struct MarkerDetectorOptions {
  // Family names (family.h grammar), at least one, no repeats. Default: apriltag_36h11.
  std::vector<std::string> families{"apriltag_36h11"};
  // Bit errors a match may have, per family: min(max_bit_errors, family.max_correctable_bits()).
  // Lower = fewer false positives from noise, fewer worn/blurred markers recovered. -1 (default)
  // = each family's max_correctable_bits(), which within the rotation-aware minimum Hamming
  // distance never confuses two ids, less where that much correction would let more than 2 % of
  // random codes read as markers (MarkerFamily::random_match_fraction): on small dense families
  // clutter then decodes (aruco_4x4_250 with 1 bit: 26 %, the three false positives with every
  // family configured on opencv-doc's 579 jpg photos and figures). By default the 4x4 ArUco
  // families and apriltag_16h5 are read without correction, aruco_5x5_1000 with 1 bit,
  // aruco_5x5_100 and apriltag_circle21h7 with 2, apriltag_25h9 with 3; all others with their full
  // bound (apriltag_36h11: 5 bits, 1.5 %). bit_errors_for() gives the bound in force. Under the
  // default a reading is also refused when its uncertain cells, counted as erasures, bring it
  // over the same 2 % (aruco_4x4_50 with 3 of 16 cells uncertain: 2.4 %; a reading with no
  // correction and no uncertain cell is always taken).
  // Markers of other families. The minimum distances say nothing about codes that other
  // families were designed to make: 16 DICT_6X6_1000 codes lie within 36h11's 5 bits of a turned
  // 36h11 code, apriltag_circle49h12 carries apriltag_41h12's rings around the same border square.
  // So whatever the bound, a reading is refused when the print of a marker of any other built-in
  // family (configured or not) explains its cells at least as well as the id read
  // (markers/foreign_codes.h); a marker of another family then reads as one of these only when
  // at least half of the cells that tell the two apart are misread, and the defaults need no
  // lowering for families that share a frame. And a corrected reading counts its wrong reference
  // cells (border, quiet zone) as uncertain ones: damage there and corrected bits together are
  // what parts of other markers look like. Every code of all 28 families, drawn in each of its
  // four turns, reads as no other family's marker (detect/marker_detector_cross_family_test).
  int max_bit_errors = -1;
  // Speed/range knob: quads are searched on the image shrunk by this factor (area averaging),
  // then every corner is refined and every cell sampled on the full-resolution image, so corner
  // accuracy does not depend on it. 2 cuts the search cost (about a quarter of the pixels) but
  // misses more small markers. Measured numbers per setting: see the end of this file.
  // Integer 1..8, default 1.
  int decimation = 1;
  // Threads for the per-quad work (refinement, sampling, decoding). The result is identical for
  // every value. Integer >= 1, default 1.
  int threads = 1;
  // Least grey range (max - min over about 12 x 12 px of the searched image) where an edge can
  // be: lower finds fainter markers (haze, contrast 0.2) at the cost of more candidates in flat,
  // noisy regions; higher skips more texture. Grey levels 1..255, default 20.
  int min_contrast_grey = 20;
  // Noise adaptation. The searched image's sensor noise is estimated on every call (a robust
  // statistic of a 3x3 second difference on a 1-in-64 pixel subsample, about 0.4 M instructions
  // at 1280x720). Where it exceeds a fifth of min_contrast_grey (4 grey levels by default), noise
  // alone would pass the threshold's contrast test almost everywhere and every speck would become
  // a contour, so the searched image is Gaussian-smoothed with a sigma proportional to the noise
  // (about 1.1 px at 10 grey levels, at most 3 px) before thresholding. Refinement and cell
  // sampling still read the unsmoothed full-resolution image, so corner accuracy and the decoded
  // cells are unchanged; only segmentation sees the smoothed copy. Images below the limit are
  // searched exactly as without it (measured effect: bench/README.md, "What the detector's
  // options cost"). false = never smooth, e.g. for markers of a pixel or two per cell in noise,
  // which smoothing can merge into their surroundings. Default true.
  bool adapt_to_noise = true;
  // Smallest printed-square side searched and reported (the mean of its four sides),
  // full-resolution pixels. Raise it to skip small clutter (faster on textured scenes) when
  // markers are known to be large. Default 8, at least 4.
  double min_side_px = 8;
  // Fraction of a family's fixed cells (its black border, white rings and the quiet-zone ring
  // around a black border) that may show the wrong colour, as where a hand or a cable covers part
  // of the border. 0 rejects any covered border cell; the bounded bit correction still guards the
  // id. 0..0.5, default 0.2.
  double max_border_error_fraction = 0.2;
  // Sub-pixel corner refinement on the full-resolution image (edge profiles across each side,
  // robust line fits, intersections). Turning it off saves ~10 % of the time and leaves corners
  // at the segmentation's accuracy (about half a searched pixel): only for a quick look.
  // Default true.
  bool refine_corners = true;
  // Corners from the marker's whole pattern (with refine_corners): a marker whose printed square
  // is under 60 px, once decoded, has its grid fitted to the image by least squares over every
  // cell edge it shows (the known cells blurred by a fitted Gaussian, light and dark levels as
  // planes), where the border's four sides alone give few samples pulled by the neighbouring cell
  // edges, by blur, noise and JPEG. The fit is kept only when it converges, lowers the residual,
  // explains the pixels down to about the image's noise and moves no corner by more than 0.6
  // cell; otherwise the border's corners stay (as under motion blur, which its model does not
  // explain). A marker whose border cells are under 2 px, where the side refinement can fail, is
  // then also read from the segmentation's corners and kept only if the fit succeeds. It costs
  // about a quarter of the frame's time with many small markers, and cuts small markers' corner
  // error several times (bench/README.md, "What the detector's options cost"). false = the
  // border's sides only, for speed on many markers. Default true.
  bool refine_from_pattern = true;
  // Markers printed with a narrow margin to the edge of what carries them (tags on the faces of
  // foam cubes and boxes, a quarter to one cell of paper to the face's edge), with a darker face,
  // a shadow or another tag right beyond: the paper, a pixel or two wide, is dark in the
  // threshold's mask, the border and what lies beyond make one blob that is no quad, and the
  // marker is not found. true = such blobs (20..320 searched px across, a fifth of their box dark
  // or more) are cut where the image shows a light ridge through them and where they touch only
  // at a corner, and their pieces tried again: more such tags found, a few of them with a corner
  // 2..3 px off where a side still runs partly along the paper's edge. Off by default because
  // most blobs of a textured background that give no quad are cut too, which costs about 40 %
  // more time on such frames (bench/README.md, "What the detector's options cost"). Default false.
  bool cut_blob_necks = false;

  void validate() const;
  // The bit errors a match of `family` may have under these options (see max_bit_errors).
  int bit_errors_for(const MarkerFamily& family) const;
};

struct MarkerDetection {
  const MarkerFamily* family = nullptr;  // one of the configured families (never null)
  int id = 0;
  // Printed square's corners TL, TR, BR, BL as printed (file comment), sub-pixel.
  std::array<Eigen::Vector2d, 4> corners_px;
  // Bits corrected to reach the code of `id` (0 .. the family's bound).
  int hamming = 0;
  // Decision margin: how clearly the sampled cells were black or white, the smallest over the
  // data cells of |cell grey - threshold| in grey levels (0 = a cell right at the threshold).
  double margin = 0;
};

class MarkerDetector {
 public:
  // Builds the code lookups for the families (tens of ms for the largest): build one detector
  // and reuse it. Throws InvalidArgument for bad options.
  explicit MarkerDetector(MarkerDetectorOptions options = {});
  ~MarkerDetector();
  MarkerDetector(MarkerDetector&&) noexcept;
  MarkerDetector& operator=(MarkerDetector&&) noexcept;

  // Every marker found, sorted by family (in the options' order) then id. Nothing found is an
  // empty vector, not an error. const and reentrant: several threads may share one detector.
  std::vector<MarkerDetection> detect(const GrayImageView& image) const;

  const MarkerDetectorOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Decimation loses the smallest markers first (2: every marker from about 20 px, 4: from about
// 60 px); corner accuracy is the same at every setting. Measured recall and time per setting:
// bench/README.md, "What the detector's options cost".

}  // namespace waymark
