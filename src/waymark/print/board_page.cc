#include <waymark/print/board_page.h>

#include <algorithm>
#include <cstdint>

namespace waymark {

void add_marker_cells(VectorPage& page, const MarkerFamily& family, int id, double left_m,
                      double top_m, double side_m) {
  const int cells = family.grid_cells();
  const std::uint64_t code = family.code(id);
  add_black_cell_runs(page, left_m, top_m, side_m / cells, cells, cells, [&](int col, int row) {
    return !family.is_white(code, {col, row});
  });
}

FramedBoardPage framed_board_page(double board_width_m, double board_height_m, double margin_m,
                                  const std::string& label, const Paper& paper,
                                  std::string_view what) {
  const double framed_width_m = board_width_m + 2 * margin_m;
  const double framed_height_m = board_height_m + 2 * margin_m;
  const double label_width_m = estimated_text_width_m(label, kLabelFontSizeM);
  const double content_width_m = std::max(framed_width_m, label_width_m);
  const PagePlacement placed =
      place_on_paper(paper, content_width_m, framed_height_m + kLabelBandM, what);

  FramedBoardPage framed;
  framed.page.width_m = placed.page_width_m;
  framed.page.height_m = placed.page_height_m;
  framed.board_left_m = placed.content_left_m + 0.5 * (content_width_m - framed_width_m) + margin_m;
  framed.board_top_m = placed.content_top_m + margin_m;
  framed.page.labels.push_back(
      PageText{label, placed.content_left_m + 0.5 * (content_width_m - label_width_m),
               placed.content_top_m + framed_height_m + kLabelBaselineM, kLabelFontSizeM});
  return framed;
}

}  // namespace waymark
