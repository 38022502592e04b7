#pragma once
// A printable page made of black rectangles and text labels, and its writers: SVG, PDF and PNG,
// all at exact physical size, so a target printed at 100 % scale measures what its spec says.
//
// Page coordinates: metres, origin at the page's top-left corner, x to the right, y DOWN, as a
// reader looks at the printed sheet (SVG's and the PNG's convention; the PDF writer flips y for
// PDF's bottom-left origin). The page is white paper; only the rectangles and labels get ink.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace waymark {

// A black filled, axis-aligned rectangle.
struct PageRect {
  double x_m = 0;  // left edge
  double y_m = 0;  // top edge
  double width_m = 0;
  double height_m = 0;
};

// A line of text, anchored at the left end of its baseline. Writers use Helvetica (PDF), a
// Helvetica-like sans serif (SVG) or OpenCV's Hershey simplex font scaled to the same size (PNG).
struct PageText {
  std::string text;  // printable ASCII only (every writer can show it without font embedding)
  double x_m = 0;    // left end of the baseline
  double baseline_y_m = 0;
  double font_size_m = 0;  // the em size: 3 mm is a small but readable label
};

struct VectorPage {
  double width_m = 0;
  double height_m = 0;
  std::vector<PageRect> black_rects;
  std::vector<PageText> labels;

  // Throws InvalidArgument unless the page size is positive and finite, every rectangle has a
  // positive size and lies on the page, and every label is non-empty printable ASCII with a
  // positive font size and a finite position.
  void validate() const;
};

// The small label printed below a target (what it is and its size): font size, the band of paper
// it takes below the target's white margin, and where its baseline lies in that band (from the
// band's top). 3 mm text is readable at arm's length and small beside any usable target.
constexpr double kLabelFontSizeM = 0.003;
constexpr double kLabelBandM = 0.006;
constexpr double kLabelBaselineM = 0.004;

// Adds the black cells of a grid of `cols` x `rows` square cells of side `cell_m` whose top-left
// corner lies at (left_m, top_m): one rectangle per horizontal run of consecutive black cells, so
// files stay small. is_black(col, row) says whether a cell is inked (col 0 = left, row 0 = top).
// Run edges are computed as left_m + col * cell_m, so cells of one grid tile exactly.
void add_black_cell_runs(VectorPage& page, double left_m, double top_m, double cell_m, int cols,
                         int rows, const std::function<bool(int col, int row)>& is_black);

// An estimate of a label's width for layout: 0.6 em per character, about Helvetica's average
// over digits and lower case. The PNG writer shrinks its Hershey text to stay within it.
double estimated_text_width_m(std::string_view text, double font_size_m);

// The paper a sheet is laid out on.
struct Paper {
  std::string name;     // "fit", "a4" or "letter"
  double width_m = 0;   // portrait width; 0 for fit
  double height_m = 0;  // portrait height; 0 for fit

  bool is_fit() const { return width_m == 0; }
};

// "fit" (a page exactly as big as its content), "a4" (210 x 297 mm) or "letter" (8.5 x 11 in),
// case-insensitive. Throws InvalidArgument naming the text and the choices.
Paper parse_paper(std::string_view text);

// Blank border kept on a4 and letter pages: most printers cannot ink their outer 4-6 mm.
constexpr double kPaperMarginM = 0.010;

enum class Orientation { kPortrait, kLandscape };

// Where content of a given size lands: the page's size and the content's top-left corner on it.
struct PagePlacement {
  double page_width_m = 0;
  double page_height_m = 0;
  double content_left_m = 0;
  double content_top_m = 0;
};

// Places content of content_width_m x content_height_m on `paper` in `orientation`, centred within
// kPaperMarginM of every edge; nullopt when it does not fit. For fit paper the page is exactly the
// content (orientation ignored).
std::optional<PagePlacement> try_place_on_paper(const Paper& paper, Orientation orientation,
                                                double content_width_m, double content_height_m);

// As try_place_on_paper, portrait first, then landscape. Throws InvalidArgument naming `what`,
// both sizes in mm and the remedies (smaller target, fewer items, bigger paper or --page fit) when
// it fits neither way.
PagePlacement place_on_paper(const Paper& paper, double content_width_m, double content_height_m,
                             std::string_view what);

// How write_vector_page() renders.
struct PageWriteOptions {
  // PNG only: resolution in dots per inch, written into the PNG's pHYs chunk so that printing
  // software keeps the physical size. Raise it for small targets (a 10 mm marker of 6 cells gets
  // 118 px at 300 dpi: 19.7 px per cell) or a printer with a finer native resolution.
  // Range 10..4800, default 300.
  int png_dpi = 300;

  // Throws InvalidArgument when png_dpi is out of range.
  void validate() const;
};

// The SVG document: width and height in mm, a viewBox in mm and every shape in mm, so one user
// unit is one millimetre at any zoom. The white page is an explicit rectangle (viewers would
// otherwise show transparency); black rectangles are <rect> elements of a fill="black" group.
std::string page_svg(const VectorPage& page);

// A PDF 1.4 document with one page per VectorPage: MediaBox in points (1 pt = 1/72 in, so a page
// of w metres is w / 0.0254 * 72 pt wide), rectangles as `re` paths filled once per page, labels
// in the standard Type 1 font Helvetica (no embedding needed). Throws InvalidArgument for no page.
std::string pages_pdf(std::span<const VectorPage> pages);

// The page rasterised at `dpi` as an 8-bit gray PNG (0 = ink, 255 = paper), of
// round(width_m * dpi / 0.0254) x round(height_m * dpi / 0.0254) pixels, with a pHYs chunk of
// round(dpi / 0.0254) pixels per metre on both axes placed right after IHDR.
//
// Sub-pixel edges: every rectangle edge is snapped to the nearest pixel boundary, boundary
// round(x_m * dpi / 0.0254) for an edge at x_m, and a rectangle inks exactly the pixels between
// its snapped edges. So each edge is within half a pixel of its true place, equal cells differ by
// at most one pixel, adjacent cells neither overlap nor leave a gap, and the image is pure black
// and white (no blurred edges that a detector would see as a shifted border). Labels are drawn
// anti-aliased. Throws InvalidArgument when dpi is out of PageWriteOptions' range or the image
// would exceed 200 megapixels.
std::vector<std::uint8_t> page_png(const VectorPage& page, int dpi);

// The CRC-32 that PNG chunks carry (ISO 3309 / ITU-T V.42, reflected polynomial 0xEDB88320,
// as zlib's crc32()): CRC32("123456789") = 0xCBF43926.
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

// Writes `page` to `path` in the format its extension names (.svg, .pdf, .png; any case),
// atomically (io/atomic_file.h): a failure leaves an existing file as it was. Throws
// InvalidArgument for an unknown extension or invalid options/page, IoError when the path cannot
// be written.
void write_vector_page(const std::filesystem::path& path, const VectorPage& page,
                       const PageWriteOptions& options = {});

}  // namespace waymark
