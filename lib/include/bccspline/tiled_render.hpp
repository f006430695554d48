#pragma once
#include "bccspline/export.hpp"
#include <memory>
#include <string>
#include <vector>

#include "bccspline/prefilter.hpp"
#include "bccspline/render.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// A frame split over several OpenCL devices. Each device has its own Context (context, queue,
// programs), its own kernel table (table method) and its own copy of the volume; the frame is cut into bands of
// rows that the devices take from a shared queue as they finish the previous one, so a device
// renders in proportion to its measured speed. Every pixel is computed exactly as by a single
// Renderer, so the image is the same whichever device renders which band (for devices that
// compute alike; the same device opened twice certainly does).
class TiledRenderer {
 public:
  // One device per selector (Context's syntax); the same selector twice opens the device twice.
  // `method` as Renderer's, resolved once for every tile on the first device (automatic: its
  // choice by the speed of values); the table method tabulates with `table`.
  TiledRenderer(const std::vector<std::string>& selectors, const Filter& filter, const TableOptions& table = {},
                KernelMethod method = KernelMethod::table);
  // Every OpenCL device present. Throws Error when there is none.
  static TiledRenderer all_devices(const Filter& filter, const TableOptions& table = {},
                                   KernelMethod method = KernelMethod::table);
  ~TiledRenderer();
  TiledRenderer(TiledRenderer&&) noexcept;
  TiledRenderer& operator=(TiledRenderer&&) noexcept;

  // The data to render: a volume uploaded to every device, prefiltered on each device
  // (prefilter.hpp; interpolation by the lattice values of the method's kernel) unless
  // `prefilter` is none (and `boundary` mirror). Extrapolated coefficients reach beyond the
  // volume's box: cast through it with RenderOptions::bounds = volume_box(volume).
  void load_volume(const Volume& volume, Prefilter prefilter = Prefilter::none, Boundary boundary = Boundary::mirror);

  // Renders the whole frame; `seconds` is the wall time of the frame. What the frame needs once per
  // device (Renderer::prepare: the gradient volume) is made first, side by side, and its wall time
  // reported apart in `gradient_volume_seconds` (0 once made).
  RenderResult render(const Camera& camera, const RenderOptions& options);
  // Rows [row_begin, row_end) of the frame only, as images of that many rows, split over the
  // devices as render() splits the frame (the same pixels); the progress callback counts the
  // fraction of these rows. A frame too large to hold whole is rendered this way, in bands.
  RenderResult render_rows(const Camera& camera, const RenderOptions& options, int row_begin, int row_end);

  int devices() const;
  const Filter& filter() const;
  // The method in use: exact or table.
  KernelMethod method() const;
  // Device i's context and kernel table (0 ≤ i < devices()), for work of one's own on the same
  // devices. Throws InvalidArgument for another i, and table() for the exact method, which has none.
  Context& context(int device);
  const KernelTable& table(int device) const;
  // Rows each device rendered in the last frame (or band of rows), in device order.
  const std::vector<int>& rows_rendered() const;

 private:
  struct BCCSPLINE_NO_EXPORT Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bccspline
