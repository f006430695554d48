#include "bccspline/study/contact_sheet.hpp"

#ifndef BCCSPLINE_WITH_IMAGE_IO
#define BCCSPLINE_WITH_IMAGE_IO 1
#endif
#if BCCSPLINE_WITH_IMAGE_IO
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#endif

#include <algorithm>
#include <fstream>

#include "bccspline/error.hpp"

namespace bccspline {
#if !BCCSPLINE_WITH_IMAGE_IO
// Labels are drawn by OpenImageIO: without it (BCCSPLINE_WITH_IMAGE_IO=OFF) there are no sheets.
Image contact_sheet(const std::vector<Panel>&, const SheetOptions&) {
  throw Error("cannot draw a contact sheet: this build of bccspline has no image files (built with "
              "BCCSPLINE_WITH_IMAGE_IO=OFF, without OpenImageIO)");
}
#else
namespace {

int text_width(const std::string& text, int font_size, const std::string& font) {
  if (text.empty()) return 0;
  OIIO::ROI size = OIIO::ImageBufAlgo::text_size(text, font_size, font);
  // text_size returns inverted bounds (xbegin = INT_MAX, xend = INT_MIN) for text with no ink;
  // ROI::width() would overflow on them.
  if (!size.defined() || size.xend <= size.xbegin) return 0;
  return size.width();
}

// The largest font size up to `wanted` at which every text fits into `width` pixels.
int fitting_size(const std::vector<std::string>& texts, int width, int wanted, const std::string& font) {
  int size = wanted;
  for (const std::string& t : texts)
    while (size > 6 && text_width(t, size, font) > width) --size;
  return size;
}

// Prints `text` centred on x (baseline y) into the sheet.
void draw_text(OIIO::ImageBuf& sheet, int x_centre, int baseline, const std::string& text, int font_size,
               const SheetOptions& o) {
  if (text.empty()) return;
  int width = text_width(text, font_size, o.font);
  float colour[3] = {o.text[0], o.text[1], o.text[2]};
  if (!OIIO::ImageBufAlgo::render_text(sheet, x_centre - width / 2, baseline, text, font_size, o.font, colour))
    throw InvalidArgument("cannot draw the label '" + text + "' with font '" + o.font + "': " + sheet.geterror());
}

}  // namespace

Image contact_sheet(const std::vector<Panel>& panels, const SheetOptions& o) {
  if (panels.empty()) throw InvalidArgument("a contact sheet needs at least one panel");
  if (o.columns < 1) throw InvalidArgument("a contact sheet needs at least one column");
  if (!std::ifstream(o.font)) throw FileError("cannot open the label font '" + o.font + "' (package fonts-dejavu-core)");
  int cell_w = 0, cell_h = 0;
  for (const Panel& p : panels) {
    if (p.image.channels != 3) throw InvalidArgument("contact sheet panel '" + p.label + "' is not an RGB image");
    cell_w = std::max(cell_w, p.image.width);
    cell_h = std::max(cell_h, p.image.height);
  }
  int columns = std::min<int>(o.columns, static_cast<int>(panels.size()));
  int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  int title_h = o.title.empty() ? 0 : o.label_height + o.gap;
  int W = o.gap + columns * (cell_w + o.gap);
  int H = o.gap + title_h + rows * (cell_h + o.label_height + o.gap);

  // Labels shrink (all alike) rather than run into their neighbours.
  std::vector<std::string> labels;
  for (const Panel& p : panels) labels.push_back(p.label);
  int label_size = fitting_size(labels, cell_w - 4, static_cast<int>(o.font_size), o.font);
  int title_size = fitting_size({o.title}, W - 2 * o.gap, static_cast<int>(o.font_size), o.font);

  OIIO::ImageBuf sheet(OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::FLOAT));
  float bg[3] = {o.background[0], o.background[1], o.background[2]};
  OIIO::ImageBufAlgo::fill(sheet, bg);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Image& img = panels[i].image;
    int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    int x0 = o.gap + col * (cell_w + o.gap) + (cell_w - img.width) / 2;
    int y0 = o.gap + title_h + row * (cell_h + o.label_height + o.gap) + (cell_h - img.height) / 2;
    OIIO::ROI roi(x0, x0 + img.width, y0, y0 + img.height, 0, 1, 0, 3);
    sheet.set_pixels(roi, OIIO::TypeDesc::FLOAT, img.pixels.data());
    int label_baseline = o.gap + title_h + row * (cell_h + o.label_height + o.gap) + cell_h +
                         static_cast<int>(o.label_height * 0.5f + o.font_size * 0.4f);
    draw_text(sheet, o.gap + col * (cell_w + o.gap) + cell_w / 2, label_baseline, panels[i].label, label_size, o);
  }
  if (!o.title.empty())
    draw_text(sheet, W / 2, o.gap + static_cast<int>(o.label_height * 0.5f + o.font_size * 0.4f), o.title, title_size, o);

  Image out(W, H, 3);
  sheet.get_pixels(OIIO::ROI(0, W, 0, H, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, out.pixels.data());
  return out;
}

#endif
}  // namespace bccspline
