#include <waymark/print/vector_page.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>
#include <waymark/io/atomic_file.h>

namespace waymark {
namespace {

constexpr double kMetresPerInch = 0.0254;
constexpr double kPointsPerInch = 72.0;
// Rounding slack when checking that shapes lie on the page (a nanometre).
constexpr double kSlackM = 1e-9;
constexpr double kMaxPngPixels = 200e6;
// The longest page side written: a 5 m floor marker for a drone still fits; a length typed
// with the wrong unit (25m for 25mm) is refused instead of becoming a page of kilometres.
constexpr double kMaxPageSideM = 10.0;
constexpr int kMinDpi = 10;
constexpr int kMaxDpi = 4800;

bool finite(double v) { return std::isfinite(v); }

// `value` with at most `decimals` decimals and no trailing zeros: "8.3333", "50", "0".
std::string number(double value, int decimals) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::fixed, decimals);
  std::string text(buffer.data(), result.ptr);
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

std::string mm(double metres) { return number(metres * 1e3, 4); }

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool printable_ascii(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c <= 0x7e; });
}

// ---- SVG ----

std::string svg_escaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// ---- PDF ----

std::string pdf_escaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '(' || c == ')' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

double points(double metres) { return metres / kMetresPerInch * kPointsPerInch; }
std::string pt(double metres) { return number(points(metres), 3); }

// The page's drawing operators, in PDF's frame: origin bottom-left, y up, points.
std::string pdf_content(const VectorPage& page) {
  std::string content = "0 g\n";
  for (const PageRect& r : page.black_rects) {
    content += pt(r.x_m) + " " + pt(page.height_m - r.y_m - r.height_m) + " " + pt(r.width_m) +
               " " + pt(r.height_m) + " re\n";
  }
  if (!page.black_rects.empty()) content += "f\n";
  for (const PageText& label : page.labels) {
    content += "BT /F1 " + pt(label.font_size_m) + " Tf " + pt(label.x_m) + " " +
               pt(page.height_m - label.baseline_y_m) + " Td (" + pdf_escaped(label.text) +
               ") Tj ET\n";
  }
  return content;
}

// Collects numbered objects and their byte offsets for the cross-reference table.
class PdfWriter {
 public:
  PdfWriter() { out_ = "%PDF-1.4\n"; }

  void add_object(int number, const std::string& body) {
    if (static_cast<int>(offsets_.size()) < number) offsets_.resize(number);
    offsets_[static_cast<std::size_t>(number - 1)] = out_.size();
    out_ += std::to_string(number) + " 0 obj\n" + body + "\nendobj\n";
  }

  std::string finish(int root) {
    const std::size_t xref_offset = out_.size();
    out_ += "xref\n0 " + std::to_string(offsets_.size() + 1) + "\n";
    // Every entry is exactly 20 bytes, as the format requires: 10 digits, space, 5 digits,
    // space, type, and a two-character end of line.
    out_ += "0000000000 65535 f\r\n";
    for (const std::size_t offset : offsets_) {
      char entry[21];
      std::snprintf(entry, sizeof entry, "%010zu 00000 n\r\n", offset);
      out_ += entry;
    }
    out_ += "trailer\n<< /Size " + std::to_string(offsets_.size() + 1) + " /Root " +
            std::to_string(root) + " 0 R >>\nstartxref\n" + std::to_string(xref_offset) +
            "\n%%EOF\n";
    return std::move(out_);
  }

 private:
  std::string out_;
  std::vector<std::size_t> offsets_;
};

// ---- PNG ----

void append_u32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<std::uint8_t>((value >> shift) & 0xffu));
  }
}

std::uint32_t read_u32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
         (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
}

std::vector<std::uint8_t> phys_chunk(int dpi) {
  const auto pixels_per_metre = static_cast<std::uint32_t>(std::lround(dpi / kMetresPerInch));
  std::vector<std::uint8_t> type_and_data = {'p', 'H', 'Y', 's'};
  append_u32(type_and_data, pixels_per_metre);
  append_u32(type_and_data, pixels_per_metre);
  type_and_data.push_back(1);  // unit: metre
  std::vector<std::uint8_t> chunk;
  append_u32(chunk, 9);
  chunk.insert(chunk.end(), type_and_data.begin(), type_and_data.end());
  append_u32(chunk, crc32(type_and_data));
  return chunk;
}

// The encoder's PNG with our pHYs chunk right after IHDR (and any pHYs of its own dropped, since
// PNG allows only one).
std::vector<std::uint8_t> with_phys(const std::vector<std::uint8_t>& png, int dpi) {
  constexpr std::size_t kSignature = 8;
  std::vector<std::uint8_t> out(png.begin(), png.begin() + kSignature);
  std::size_t at = kSignature;
  while (at + 12 <= png.size()) {
    const std::size_t length = read_u32(png, at);
    const std::size_t end = at + 12 + length;
    if (end > png.size()) break;
    const std::string_view type(reinterpret_cast<const char*>(png.data() + at + 4), 4);
    if (type != "pHYs") out.insert(out.end(), png.begin() + at, png.begin() + end);
    if (type == "IHDR") {
      const std::vector<std::uint8_t> phys = phys_chunk(dpi);
      out.insert(out.end(), phys.begin(), phys.end());
    }
    at = end;
  }
  if (at != png.size()) throw FormatError("the PNG encoder produced a malformed chunk list");
  return out;
}

int snapped(double metres, double px_per_m, int limit) {
  return std::clamp(static_cast<int>(std::lround(metres * px_per_m)), 0, limit);
}

void draw_label(cv::Mat& gray, const PageText& label, double px_per_m) {
  constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
  // Helvetica's capitals are 0.72 em high; the Hershey glyphs are scaled to match that, or down
  // to the layout's width estimate when they would be wider.
  const double font_px = label.font_size_m * px_per_m;
  const int thickness = std::max(1, static_cast<int>(std::lround(font_px / 15)));
  int baseline = 0;
  const cv::Size unit = cv::getTextSize(label.text, kFont, 1.0, thickness, &baseline);
  if (unit.width <= 0 || unit.height <= 0) return;  // only spaces: no ink
  const double scale =
      std::min(0.72 * font_px / unit.height,
               estimated_text_width_m(label.text, label.font_size_m) * px_per_m / unit.width);
  cv::putText(gray, label.text,
              cv::Point(static_cast<int>(std::lround(label.x_m * px_per_m)),
                        static_cast<int>(std::lround(label.baseline_y_m * px_per_m))),
              kFont, scale, cv::Scalar(0), thickness, cv::LINE_AA);
}

}  // namespace

void VectorPage::validate() const {
  if (!(width_m > 0) || !(height_m > 0) || !finite(width_m) || !finite(height_m)) {
    throw InvalidArgument("page size " + mm(width_m) + " x " + mm(height_m) +
                          " mm: both sides must be positive");
  }
  if (width_m > kMaxPageSideM || height_m > kMaxPageSideM) {
    throw InvalidArgument("page size " + mm(width_m) + " x " + mm(height_m) +
                          " mm is larger than waymark writes (10 m a side); check the target's "
                          "length and its unit");
  }
  for (const PageRect& r : black_rects) {
    const bool sized = r.width_m > 0 && r.height_m > 0 && finite(r.width_m) && finite(r.height_m);
    const bool on_page = r.x_m >= -kSlackM && r.y_m >= -kSlackM &&
                         r.x_m + r.width_m <= width_m + kSlackM &&
                         r.y_m + r.height_m <= height_m + kSlackM;
    if (!sized || !on_page) {
      throw InvalidArgument("rectangle at (" + mm(r.x_m) + ", " + mm(r.y_m) + ") mm of " +
                            mm(r.width_m) + " x " + mm(r.height_m) + " mm does not lie on the " +
                            mm(width_m) + " x " + mm(height_m) + " mm page");
    }
  }
  for (const PageText& label : labels) {
    if (label.text.empty() || !printable_ascii(label.text)) {
      throw InvalidArgument("label '" + label.text +
                            "' must be non-empty and printable ASCII (PDF's standard fonts "
                            "show nothing else without embedding)");
    }
    if (!(label.font_size_m > 0) || !finite(label.font_size_m) || !finite(label.x_m) ||
        !finite(label.baseline_y_m)) {
      throw InvalidArgument("label '" + label.text +
                            "' needs a positive font size and a finite position");
    }
  }
}

void add_black_cell_runs(VectorPage& page, double left_m, double top_m, double cell_m, int cols,
                         int rows, const std::function<bool(int col, int row)>& is_black) {
  for (int row = 0; row < rows; ++row) {
    int col = 0;
    while (col < cols) {
      if (!is_black(col, row)) {
        ++col;
        continue;
      }
      const int start = col;
      while (col < cols && is_black(col, row)) ++col;
      const double x0 = left_m + start * cell_m;
      const double x1 = left_m + col * cell_m;
      const double y0 = top_m + row * cell_m;
      const double y1 = top_m + (row + 1) * cell_m;
      page.black_rects.push_back(PageRect{x0, y0, x1 - x0, y1 - y0});
    }
  }
}

double estimated_text_width_m(std::string_view text, double font_size_m) {
  return 0.6 * font_size_m * static_cast<double>(text.size());
}

Paper parse_paper(std::string_view text) {
  const std::string name = lower(text);
  if (name == "fit") return Paper{"fit", 0, 0};
  if (name == "a4") return Paper{"a4", 0.210, 0.297};
  if (name == "letter") return Paper{"letter", 8.5 * kMetresPerInch, 11 * kMetresPerInch};
  throw InvalidArgument("page '" + std::string(text) +
                        "' is unknown; use a4, letter or fit (a page just big enough)");
}

std::optional<PagePlacement> try_place_on_paper(const Paper& paper, Orientation orientation,
                                                double content_width_m, double content_height_m) {
  if (paper.is_fit()) return PagePlacement{content_width_m, content_height_m, 0, 0};
  const bool portrait = orientation == Orientation::kPortrait;
  const double page_w = portrait ? paper.width_m : paper.height_m;
  const double page_h = portrait ? paper.height_m : paper.width_m;
  if (content_width_m > page_w - 2 * kPaperMarginM + kSlackM ||
      content_height_m > page_h - 2 * kPaperMarginM + kSlackM) {
    return std::nullopt;
  }
  return PagePlacement{page_w, page_h, 0.5 * (page_w - content_width_m),
                       0.5 * (page_h - content_height_m)};
}

PagePlacement place_on_paper(const Paper& paper, double content_width_m, double content_height_m,
                             std::string_view what) {
  for (const Orientation orientation : {Orientation::kPortrait, Orientation::kLandscape}) {
    if (const std::optional<PagePlacement> placed =
            try_place_on_paper(paper, orientation, content_width_m, content_height_m)) {
      return *placed;
    }
  }
  throw InvalidArgument(
      std::string(what) + " needs " + mm(content_width_m) + " x " + mm(content_height_m) +
      " mm, but " + paper.name + " paper holds at most " + mm(paper.width_m - 2 * kPaperMarginM) +
      " x " + mm(paper.height_m - 2 * kPaperMarginM) + " mm inside its " + mm(kPaperMarginM) +
      " mm margins (either way round); make the target smaller, print fewer ids "
      "per page or use --page fit");
}

void PageWriteOptions::validate() const {
  if (png_dpi < kMinDpi || png_dpi > kMaxDpi) {
    throw InvalidArgument("dpi " + std::to_string(png_dpi) + " is out of range; use " +
                          std::to_string(kMinDpi) + ".." + std::to_string(kMaxDpi) +
                          " (300 suits most printers)");
  }
}

std::string page_svg(const VectorPage& page) {
  page.validate();
  const std::string w = mm(page.width_m);
  const std::string h = mm(page.height_m);
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "mm\" height=\"" + h +
         "mm\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"white\"/>\n";
  // crispEdges: viewers must not anti-alias the shared edges of adjacent runs into grey seams.
  svg += "<g fill=\"black\" shape-rendering=\"crispEdges\">\n";
  for (const PageRect& r : page.black_rects) {
    svg += "<rect x=\"" + mm(r.x_m) + "\" y=\"" + mm(r.y_m) + "\" width=\"" + mm(r.width_m) +
           "\" height=\"" + mm(r.height_m) + "\"/>\n";
  }
  svg += "</g>\n";
  for (const PageText& label : page.labels) {
    svg += "<text x=\"" + mm(label.x_m) + "\" y=\"" + mm(label.baseline_y_m) +
           "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"" + mm(label.font_size_m) +
           "\" fill=\"black\">" + svg_escaped(label.text) + "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

std::string pages_pdf(std::span<const VectorPage> pages) {
  if (pages.empty()) throw InvalidArgument("a PDF needs at least one page");
  for (const VectorPage& page : pages) page.validate();
  // Objects: 1 catalog, 2 page tree, 3 font, then per page i: 4 + 2i page, 5 + 2i content.
  constexpr int kCatalog = 1;
  constexpr int kPageTree = 2;
  constexpr int kFont = 3;
  const auto page_object = [](std::size_t i) { return 4 + 2 * static_cast<int>(i); };
  PdfWriter pdf;
  pdf.add_object(kCatalog, "<< /Type /Catalog /Pages 2 0 R >>");
  std::string kids;
  for (std::size_t i = 0; i < pages.size(); ++i) {
    kids += (i == 0 ? "" : " ") + std::to_string(page_object(i)) + " 0 R";
  }
  pdf.add_object(kPageTree, "<< /Type /Pages /Kids [" + kids + "] /Count " +
                                std::to_string(pages.size()) + " >>");
  pdf.add_object(kFont,
                 "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica "
                 "/Encoding /WinAnsiEncoding >>");
  for (std::size_t i = 0; i < pages.size(); ++i) {
    const VectorPage& page = pages[i];
    const int content_object = page_object(i) + 1;
    pdf.add_object(page_object(i), "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " +
                                       pt(page.width_m) + " " + pt(page.height_m) +
                                       "] /Resources << /Font << /F1 3 0 R >> >> /Contents " +
                                       std::to_string(content_object) + " 0 R >>");
    const std::string content = pdf_content(page);
    pdf.add_object(content_object, "<< /Length " + std::to_string(content.size()) +
                                       " >>\nstream\n" + content + "endstream");
  }
  return pdf.finish(kCatalog);
}

std::vector<std::uint8_t> page_png(const VectorPage& page, int dpi) {
  PageWriteOptions{dpi}.validate();
  page.validate();
  const double px_per_m = dpi / kMetresPerInch;
  const double cols = std::round(page.width_m * px_per_m);
  const double rows = std::round(page.height_m * px_per_m);
  if (cols * rows > kMaxPngPixels) {
    throw InvalidArgument("a PNG of the " + mm(page.width_m) + " x " + mm(page.height_m) +
                          " mm page at " + std::to_string(dpi) + " dpi would have " +
                          number(cols * rows / 1e6, 0) +
                          " megapixels; lower the dpi or write SVG or PDF instead");
  }
  const int width = std::max(1, static_cast<int>(cols));
  const int height = std::max(1, static_cast<int>(rows));
  cv::Mat gray(height, width, CV_8UC1, cv::Scalar(255));
  for (const PageRect& r : page.black_rects) {
    const int x0 = snapped(r.x_m, px_per_m, width);
    const int x1 = snapped(r.x_m + r.width_m, px_per_m, width);
    const int y0 = snapped(r.y_m, px_per_m, height);
    const int y1 = snapped(r.y_m + r.height_m, px_per_m, height);
    if (x1 > x0 && y1 > y0) gray(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(0);
  }
  for (const PageText& label : page.labels) draw_label(gray, label, px_per_m);
  std::vector<std::uint8_t> encoded;
  if (!cv::imencode(".png", gray, encoded)) {
    throw IoError("OpenCV could not encode a " + std::to_string(width) + " x " +
                  std::to_string(height) + " PNG");
  }
  return with_phys(encoded, dpi);
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> entries{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      entries[n] = c;
    }
    return entries;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const std::uint8_t byte : bytes) crc = table[(crc ^ byte) & 0xffu] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

void write_vector_page(const std::filesystem::path& path, const VectorPage& page,
                       const PageWriteOptions& options) {
  options.validate();
  const std::string extension = lower(path.extension().string());
  std::string contents;
  if (extension == ".svg") {
    contents = page_svg(page);
  } else if (extension == ".pdf") {
    contents = pages_pdf(std::span<const VectorPage>(&page, 1));
  } else if (extension == ".png") {
    const std::vector<std::uint8_t> png = page_png(page, options.png_dpi);
    contents.assign(png.begin(), png.end());
  } else {
    throw InvalidArgument("cannot write '" + path.string() + "': unknown extension '" +
                          path.extension().string() + "'; use .svg, .pdf or .png");
  }
  write_file_atomically(path, contents);
}

}  // namespace waymark
