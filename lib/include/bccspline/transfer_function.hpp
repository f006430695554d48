#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace bccspline BCCSPLINE_EXPORT {

// A 1D transfer function for direct volume rendering: control points (value, r, g, b, α) sorted
// by value, linearly interpolated between them and held constant beyond the first and the last.
// α is the opacity of a slab one lattice spacing h thick; the ray caster corrects it for its
// step s (in units of h) as 1 − (1 − α)^s, so images do not depend on the step's size.
struct TransferFunction {
  struct ControlPoint {
    double value = 0.0;
    std::array<double, 3> color{1.0, 1.0, 1.0};
    double opacity = 0.0;
  };
  std::vector<ControlPoint> points;

  // Colour and opacity at a value (zero opacity, black, for an empty function).
  std::array<double, 4> at(double value) const;
  // Checks: at least one point, values finite and strictly increasing, colours and opacities in
  // [0, 1]. Throws Error naming the point (by its position, counting from 1).
  void validate() const;

  // Parses a transfer-function file, either
  //   text:  one control point per line, "value r g b alpha" (whitespace or commas between them),
  //          '#' starts a comment, blank lines are ignored; or
  //   JSON:  {"points": [{"value": v, "color": [r, g, b], "opacity": a}, ...]}
  //          or [[v, r, g, b, a], ...]
  // (JSON when the first non-blank character is '{' or '['). Throws Error naming the file, the
  // line or point and the problem.
  static TransferFunction parse(const std::string& text, const std::string& source_name);
  static TransferFunction read(const std::string& path);

  // A grey ramp from `lo` (transparent) to `hi` (opacity 0.2 per h), for a first look at data.
  static TransferFunction ramp(double lo, double hi);
  // The default for values spanning [min, max]: the ramp over their upper 70 %, which leaves the
  // background of a scan (air, the low values) transparent.
  static TransferFunction for_range(double min, double max);
  // The default for a scanned volume, from the histogram of its samples: Otsu's threshold t0
  // splits the background (air) from the object, a second Otsu threshold t1 over the values
  // above t0 splits the object's two main classes of material, and q is the 99th percentile of
  // the values above t0. Transparent below t0, a faint grey context from t0 to t1 (opacity up to
  // 0.08 per h), rising to a bright, nearly opaque structure at q (0.6 per h): the denser class
  // shows as a surface, the lighter one as a veil around it. Falls back to for_range where the
  // thresholds do not separate (fewer than three distinct levels); a constant volume is an
  // InvalidArgument, as for ramp.
  static TransferFunction from_histogram(const float* samples, std::size_t count);
  // The same from the histogram alone, for samples counted in pieces (the chunks of a volume
  // larger than memory, bccspline.dask): min and max the samples' extremes (finite, min < max)
  // and counts[b] the samples in bin b of kHistogramBins, where a value v falls in bin
  // min(⌊(v − min)·s⌋, kHistogramBins − 1), s = kHistogramBins / (max − min) (in double
  // precision, as the overload above counts them).
  static constexpr std::size_t kHistogramBins = 256;
  static TransferFunction from_histogram(const std::vector<double>& counts, double min, double max);
  // Adds `count` samples to `counts` (kHistogramBins bins over [min, max], as above), the
  // histogram from_histogram takes: the samples of a volume counted piece by piece. Nothing is
  // counted unless min < max, both finite (from_histogram refuses such a range itself); a
  // sample outside [min, max] or not finite is an InvalidArgument.
  static void count_histogram(const float* samples, std::size_t count, double min, double max,
                              std::vector<double>& counts);
  // The same function with its opacities, given for a slab `from` thick, converted to a slab `to`
  // thick: α' = 1 − (1 − α)^(to / from). The library's opacities are per lattice spacing h, so a
  // transfer function specified per millimetre (as VTK's unit distance) becomes, for a volume of
  // spacing h mm, with_opacity_per(1.0, h).
  TransferFunction with_opacity_per(double from, double to) const;
};

}  // namespace bccspline
