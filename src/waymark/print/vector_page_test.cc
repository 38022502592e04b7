#include <waymark/print/vector_page.h>

#include <charconv>
#include <cstdint>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>
#include <waymark/io/temp_folder_test.h>

namespace waymark {
namespace {

std::uint32_t crc_of(std::string_view text) {
  return crc32(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()),
                                             text.size()));
}

// A 50 x 20 mm page with one 2 x 2 mm square at (1 mm, 1 mm) and a label.
VectorPage small_page() {
  VectorPage page;
  page.width_m = 0.050;
  page.height_m = 0.020;
  page.black_rects.push_back(PageRect{0.001, 0.001, 0.002, 0.002});
  page.labels.push_back(PageText{"a<b>&(c)", 0.005, 0.015, 0.003});
  return page;
}

TEST(Crc32, MatchesStandardCheckValue) {
  EXPECT_EQ(crc_of("123456789"), 0xCBF43926u);
  EXPECT_EQ(crc_of(""), 0u);
  // The CRC of a PNG IEND chunk (type only, no data) is fixed by the format: AE 42 60 82.
  EXPECT_EQ(crc_of("IEND"), 0xAE426082u);
}

TEST(AddBlackCellRuns, MergesConsecutiveBlackCellsOfARow) {
  VectorPage page;
  // Row 0: X X X . X ; row 1: . . . . .; row 2: X . X . X
  const std::vector<std::string> rows = {"XXX.X", ".....", "X.X.X"};
  add_black_cell_runs(page, 0.010, 0.020, 0.001, 5, 3,
                      [&](int col, int row) { return rows[row][col] == 'X'; });
  ASSERT_EQ(page.black_rects.size(), 5u);
  EXPECT_NEAR(page.black_rects[0].x_m, 0.010, 1e-12);
  EXPECT_NEAR(page.black_rects[0].y_m, 0.020, 1e-12);
  EXPECT_NEAR(page.black_rects[0].width_m, 0.003, 1e-12);
  EXPECT_NEAR(page.black_rects[0].height_m, 0.001, 1e-12);
  EXPECT_NEAR(page.black_rects[1].x_m, 0.014, 1e-12);
  EXPECT_NEAR(page.black_rects[1].width_m, 0.001, 1e-12);
  EXPECT_NEAR(page.black_rects[2].y_m, 0.022, 1e-12);
}

TEST(PageSvg, SizesInMillimetresAndShapesEscaped) {
  const std::string svg = page_svg(small_page());
  EXPECT_NE(svg.find("width=\"50mm\" height=\"20mm\" viewBox=\"0 0 50 20\""), std::string::npos)
      << svg;
  EXPECT_NE(svg.find("<rect x=\"1\" y=\"1\" width=\"2\" height=\"2\"/>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">a&lt;b&gt;&amp;(c)</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find("font-size=\"3\""), std::string::npos) << svg;
}

// Byte offsets of objects as the PDF's own cross-reference table states them.
struct Xref {
  std::size_t start = 0;             // startxref's value
  std::vector<std::size_t> offsets;  // of objects 1..n
};

Xref parse_xref(const std::string& pdf) {
  Xref xref;
  const std::size_t keyword = pdf.rfind("startxref\n");
  EXPECT_NE(keyword, std::string::npos);
  xref.start = std::stoul(pdf.substr(keyword + 10));
  EXPECT_EQ(pdf.compare(xref.start, 5, "xref\n"), 0);
  std::istringstream table(pdf.substr(xref.start + 5));
  int first = -1;
  int count = 0;
  table >> first >> count;
  EXPECT_EQ(first, 0);
  const std::size_t entries = pdf.find('\n', xref.start + 5) + 1;
  for (int i = 0; i < count; ++i) {
    const std::string entry = pdf.substr(entries + 20 * static_cast<std::size_t>(i), 20);
    EXPECT_EQ(entry.size(), 20u);
    EXPECT_EQ(entry.substr(18), "\r\n") << "entry " << i << " is not 20 bytes";
    if (i == 0) {
      EXPECT_EQ(entry, "0000000000 65535 f\r\n");
      continue;
    }
    EXPECT_EQ(entry[17], 'n');
    xref.offsets.push_back(std::stoul(entry.substr(0, 10)));
  }
  return xref;
}

TEST(PagesPdf, XrefOffsetsPointAtTheirObjects) {
  const VectorPage page = small_page();
  const std::vector<VectorPage> pages = {page, page};
  const std::string pdf = pages_pdf(pages);
  ASSERT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u);
  const Xref xref = parse_xref(pdf);
  // Catalog, page tree, font, and a page and a content stream per page.
  ASSERT_EQ(xref.offsets.size(), 7u);
  for (std::size_t i = 0; i < xref.offsets.size(); ++i) {
    const std::string header = std::to_string(i + 1) + " 0 obj\n";
    EXPECT_EQ(pdf.compare(xref.offsets[i], header.size(), header), 0) << "object " << i + 1;
  }
  EXPECT_NE(pdf.find("/Count 2"), std::string::npos);
  EXPECT_NE(pdf.find("/BaseFont /Helvetica"), std::string::npos);
  EXPECT_TRUE(pdf.ends_with("%%EOF\n"));
}

TEST(PagesPdf, MediaBoxInPointsAndStreamLengthExact) {
  VectorPage a4;
  a4.width_m = 0.210;
  a4.height_m = 0.297;
  a4.black_rects.push_back(PageRect{0.0254, 0.0, 0.0254, 0.0254});  // 1 inch square, top
  const std::string pdf = pages_pdf(std::span<const VectorPage>(&a4, 1));
  // 210 mm = 595.276 pt, 297 mm = 841.89 pt (ISO 216's A4 in points).
  EXPECT_NE(pdf.find("/MediaBox [0 0 595.276 841.89]"), std::string::npos) << pdf;
  // PDF's y runs up: a 72 pt square at the top-left inch sits at y = 841.89 - 72.
  EXPECT_NE(pdf.find("72 769.89 72 72 re\nf\n"), std::string::npos) << pdf;
  const std::smatch length_match = [&] {
    std::smatch match;
    std::regex_search(pdf, match, std::regex("/Length (\\d+) >>\nstream\n"));
    return match;
  }();
  ASSERT_FALSE(length_match.empty());
  const std::size_t begin =
      static_cast<std::size_t>(length_match.position(0) + length_match.length(0));
  const std::size_t end = pdf.find("endstream", begin);
  EXPECT_EQ(end - begin, std::stoul(length_match[1].str()));
}

TEST(PagesPdf, LabelTextIsEscaped) {
  const std::string pdf = pages_pdf(std::vector<VectorPage>{small_page()});
  EXPECT_NE(pdf.find("(a<b>&\\(c\\)) Tj"), std::string::npos) << pdf;
  EXPECT_THROW(pages_pdf(std::vector<VectorPage>{}), InvalidArgument);
}

struct PngChunk {
  std::string type;
  std::vector<std::uint8_t> data;
  std::uint32_t stored_crc = 0;
  std::uint32_t computed_crc = 0;
};

std::uint32_t be32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
         (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
}

std::vector<PngChunk> png_chunks(const std::vector<std::uint8_t>& png) {
  const std::vector<std::uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));
  std::vector<PngChunk> chunks;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::size_t length = be32(png, at);
    PngChunk chunk;
    chunk.type.assign(png.begin() + static_cast<long>(at) + 4,
                      png.begin() + static_cast<long>(at) + 8);
    chunk.data.assign(png.begin() + static_cast<long>(at) + 8,
                      png.begin() + static_cast<long>(at + 8 + length));
    chunk.stored_crc = be32(png, at + 8 + length);
    chunk.computed_crc = crc32(std::span<const std::uint8_t>(png.data() + at + 4, length + 4));
    chunks.push_back(chunk);
    at += 12 + length;
  }
  EXPECT_EQ(at, png.size());
  return chunks;
}

TEST(PagePng, SizeAndPhysChunkAt300Dpi) {
  const std::vector<std::uint8_t> png = page_png(small_page(), 300);
  const std::vector<PngChunk> chunks = png_chunks(png);
  ASSERT_GE(chunks.size(), 3u);
  EXPECT_EQ(chunks[0].type, "IHDR");
  // 50 mm at 300 dpi: 590.55 px -> 591; 20 mm: 236.22 px -> 236.
  EXPECT_EQ(be32(chunks[0].data, 0), 591u);
  EXPECT_EQ(be32(chunks[0].data, 4), 236u);
  ASSERT_EQ(chunks[1].type, "pHYs");
  ASSERT_EQ(chunks[1].data.size(), 9u);
  // 300 dpi = 11811.02 pixels per metre.
  EXPECT_EQ(be32(chunks[1].data, 0), 11811u);
  EXPECT_EQ(be32(chunks[1].data, 4), 11811u);
  EXPECT_EQ(chunks[1].data[8], 1);  // unit: metre
  int phys_count = 0;
  for (const PngChunk& chunk : chunks) {
    EXPECT_EQ(chunk.stored_crc, chunk.computed_crc) << chunk.type;
    phys_count += chunk.type == "pHYs";
  }
  EXPECT_EQ(phys_count, 1);
  EXPECT_EQ(chunks.back().type, "IEND");
}

TEST(PagePng, EdgesSnapToNearestPixelBoundary) {
  VectorPage page;
  page.width_m = 0.010;
  page.height_m = 0.004;
  page.black_rects.push_back(PageRect{0.001, 0.001, 0.002, 0.002});
  const std::vector<std::uint8_t> png = page_png(page, 300);
  const cv::Mat gray = cv::imdecode(png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(gray.type(), CV_8UC1);
  // 1 mm = 11.81 px -> boundary 12; 3 mm = 35.43 px -> boundary 35: pixels 12..34 are ink.
  ASSERT_EQ(gray.cols, 118);  // 10 mm: 118.1 px
  ASSERT_EQ(gray.rows, 47);   // 4 mm: 47.2 px
  for (int x = 0; x < gray.cols; ++x) {
    EXPECT_EQ(gray.at<std::uint8_t>(20, x), x >= 12 && x <= 34 ? 0 : 255) << "x " << x;
  }
  for (int y = 0; y < gray.rows; ++y) {
    EXPECT_EQ(gray.at<std::uint8_t>(y, 20), y >= 12 && y <= 34 ? 0 : 255) << "y " << y;
  }
}

TEST(PagePng, EqualCellsDifferByAtMostOnePixelAndTile) {
  VectorPage page;
  page.width_m = 0.0100;
  page.height_m = 0.0011;
  // Eleven cells of 0.9 mm (10.63 px at 300 dpi) alternating black and white.
  add_black_cell_runs(page, 0.0001, 0, 0.0009, 11, 1, [](int col, int) { return col % 2 == 0; });
  const cv::Mat gray = cv::imdecode(page_png(page, 300), cv::IMREAD_UNCHANGED);
  std::vector<int> runs;
  int run = 0;
  const int first = 1;  // 0.1 mm = 1.18 px -> boundary 1
  std::uint8_t current = 0;
  for (int x = first; x < 118; ++x) {  // 10 mm = 118.1 px -> boundary 118
    const std::uint8_t v = gray.at<std::uint8_t>(0, x);
    if (v != current && run > 0) {
      runs.push_back(run);
      run = 0;
      current = v;
    }
    ++run;
  }
  runs.push_back(run);
  ASSERT_EQ(runs.size(), 11u);
  for (const int width : runs) EXPECT_TRUE(width == 10 || width == 11) << width;
}

TEST(WriteVectorPage, PicksFormatFromExtension) {
  TempFolder folder;
  write_vector_page(folder / "page.SVG", small_page());
  write_vector_page(folder / "page.pdf", small_page());
  write_vector_page(folder / "page.png", small_page(), PageWriteOptions{150});
  EXPECT_TRUE(read_all(folder / "page.SVG").starts_with("<?xml"));
  EXPECT_TRUE(read_all(folder / "page.pdf").starts_with("%PDF-1.4"));
  const cv::Mat png = cv::imread((folder / "page.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(png.cols, 295);  // 50 mm at 150 dpi: 295.3 px
}

TEST(WriteVectorPage, FailuresLeaveExistingFileUntouched) {
  TempFolder folder;
  const std::filesystem::path path = folder / "sheet.svg";
  write_vector_page(path, small_page());
  const std::string good = read_all(path);
  VectorPage off_page = small_page();
  off_page.black_rects.push_back(PageRect{0.049, 0.0, 0.002, 0.001});  // sticks out on the right
  EXPECT_THROW(write_vector_page(path, off_page), InvalidArgument);
  EXPECT_EQ(read_all(path), good);
  EXPECT_THROW(write_vector_page(folder / "sheet.jpg", small_page()), InvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(folder / "sheet.jpg"));
  EXPECT_THROW(write_vector_page(folder / "missing" / "sheet.svg", small_page()), IoError);
  EXPECT_THROW(write_vector_page(folder / "sheet.png", small_page(), PageWriteOptions{0}),
               InvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(folder / "sheet.png"));
}

TEST(WriteVectorPage, UnknownExtensionMessageNamesChoices) {
  TempFolder folder;
  try {
    write_vector_page(folder / "sheet.tiff", small_page());
    FAIL() << "no error";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find(".svg, .pdf or .png"), std::string::npos);
  }
}

TEST(VectorPage, RejectsBadLabelsAndSizes) {
  VectorPage page = small_page();
  page.labels[0].text = "caf\xc3\xa9";
  EXPECT_THROW(page.validate(), InvalidArgument);
  page = small_page();
  page.width_m = 0;
  EXPECT_THROW(page.validate(), InvalidArgument);
  page = small_page();
  page.black_rects[0].width_m = -0.001;
  EXPECT_THROW(page.validate(), InvalidArgument);
  page = small_page();
  page.height_m = 10.5;  // beyond the 10 m bound
  EXPECT_THROW(page.validate(), InvalidArgument);
  EXPECT_NO_THROW(small_page().validate());
}

TEST(Paper, ParsesNamesAndPlacesPortraitThenLandscape) {
  EXPECT_TRUE(parse_paper("fit").is_fit());
  const Paper a4 = parse_paper("A4");
  EXPECT_DOUBLE_EQ(a4.width_m, 0.210);
  EXPECT_DOUBLE_EQ(parse_paper("letter").height_m, 0.2794);
  EXPECT_THROW(parse_paper("a5"), InvalidArgument);

  const PagePlacement portrait = place_on_paper(a4, 0.150, 0.250, "test");
  EXPECT_DOUBLE_EQ(portrait.page_width_m, 0.210);
  EXPECT_NEAR(portrait.content_left_m, 0.030, 1e-12);
  EXPECT_NEAR(portrait.content_top_m, 0.0235, 1e-12);
  const PagePlacement landscape = place_on_paper(a4, 0.250, 0.150, "test");
  EXPECT_DOUBLE_EQ(landscape.page_width_m, 0.297);
  EXPECT_DOUBLE_EQ(landscape.page_height_m, 0.210);
  // 10 mm margins leave 190 x 277 mm.
  EXPECT_NO_THROW(place_on_paper(a4, 0.190, 0.277, "test"));
  EXPECT_THROW(place_on_paper(a4, 0.191, 0.277, "test"), InvalidArgument);
  const PagePlacement fit = place_on_paper(parse_paper("fit"), 1.5, 2.5, "test");
  EXPECT_DOUBLE_EQ(fit.page_width_m, 1.5);
  EXPECT_DOUBLE_EQ(fit.content_left_m, 0.0);
}

}  // namespace
}  // namespace waymark
