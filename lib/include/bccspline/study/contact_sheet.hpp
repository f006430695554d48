#pragma once
#include "bccspline/study/export.hpp"
#include <array>
#include <string>
#include <vector>

#include "bccspline/image.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

// One panel of a contact sheet: an RGB image with the label printed under it.
struct Panel {
  Image image;
  std::string label;
};

struct SheetOptions {
  int columns = 3;
  int gap = 8;              // pixels between panels and around the sheet
  int label_height = 30;    // the strip under each panel
  float font_size = 18.0f;  // pixels
  std::string title;        // printed above the panels when not empty
  std::array<float, 3> background{1.0f, 1.0f, 1.0f};
  std::array<float, 3> text{0.0f, 0.0f, 0.0f};
  // A TrueType font (fonts-dejavu-core). OpenImageIO 2.4 as Debian builds it draws only ASCII
  // correctly, so labels should keep to ASCII ("64^3x2", "deg").
  std::string font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
};

// Panels in rows of `columns`, each cell as large as the largest panel (smaller ones centred),
// the label centred under its panel. Throws Error for no panels, a panel that is not RGB, or a
// font that cannot be loaded (naming the font file).
Image contact_sheet(const std::vector<Panel>& panels, const SheetOptions& options = {});

}  // namespace bccspline
