#include "bccspline/tiled_render.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"

namespace bccspline {

struct TiledRenderer::Impl {
  explicit Impl(const Filter& f) : filter(f) {}
  Filter filter;
  KernelMethod method = KernelMethod::table;
  struct Device {
    std::unique_ptr<Context> context;  // heap-held: Renderer keeps a pointer into it
    std::optional<KernelTable> table;  // optional: a KernelTable has no empty state
    std::optional<Renderer> renderer;
  };
  std::vector<Device> devices;
  std::vector<int> rows;
};

TiledRenderer::TiledRenderer(const std::vector<std::string>& selectors, const Filter& filter,
                             const TableOptions& table_options, KernelMethod method)
    : impl_(std::make_unique<Impl>(filter)) {
  if (selectors.empty()) throw InvalidArgument("a tiled render needs at least one device");
  // Bad input before any device work.
  if (resolve_kernel_method(filter, method) == KernelMethod::table || method == KernelMethod::automatic)
    validate(table_options);
  for (const std::string& s : selectors) {
    Impl::Device d;
    d.context = std::make_unique<Context>(s);
    impl_->devices.push_back(std::move(d));
  }
  // One method for every tile, so that the seams do not show: the first device's choice.
  impl_->method = resolve_kernel_method(*impl_->devices.front().context, filter, method);
  if (impl_->method == KernelMethod::table) {
    resolve_table_method(filter, table_options);
    for (Impl::Device& d : impl_->devices) d.table.emplace(tabulate(*d.context, filter, table_options));
  }
}

TiledRenderer TiledRenderer::all_devices(const Filter& filter, const TableOptions& table, KernelMethod method) {
  std::vector<std::string> selectors;
  for (const DeviceInfo& d : list_devices())
    selectors.push_back(d.platform + ":" + std::to_string(d.device_index));
  if (selectors.empty()) throw InvalidArgument("no OpenCL device found");
  return TiledRenderer(selectors, filter, table, method);
}

TiledRenderer::~TiledRenderer() = default;
TiledRenderer::TiledRenderer(TiledRenderer&&) noexcept = default;
TiledRenderer& TiledRenderer::operator=(TiledRenderer&&) noexcept = default;

int TiledRenderer::devices() const { return static_cast<int>(impl_->devices.size()); }
const Filter& TiledRenderer::filter() const { return impl_->filter; }
KernelMethod TiledRenderer::method() const { return impl_->method; }
const std::vector<int>& TiledRenderer::rows_rendered() const { return impl_->rows; }

namespace {
void check_device(int device, int devices) {
  if (device < 0 || device >= devices)
    throw InvalidArgument("device " + std::to_string(device) + " of a tiled render over " + std::to_string(devices) +
                          " devices");
}
}  // namespace

Context& TiledRenderer::context(int device) {
  check_device(device, devices());
  return *impl_->devices[device].context;
}

const KernelTable& TiledRenderer::table(int device) const {
  check_device(device, devices());
  if (!impl_->devices[device].table)
    throw InvalidArgument("a tiled render by the exact method has no kernel table");
  return *impl_->devices[device].table;
}

void TiledRenderer::load_volume(const Volume& volume, Prefilter prefilter_kind, Boundary boundary) {
  const Filter& f = impl_->filter;
  const bool plain = prefilter_kind == Prefilter::none && boundary == Boundary::mirror;
  for (auto& d : impl_->devices) {
    if (d.table) {
      d.renderer.emplace(*d.context, *d.table, plain ? volume : prefilter(*d.context, volume, *d.table, prefilter_kind, boundary));
    } else {
      d.renderer.emplace(*d.context, f, plain ? volume : prefilter(*d.context, volume, f, prefilter_kind, boundary),
                         KernelMethod::exact);
    }
  }
}

RenderResult TiledRenderer::render(const Camera& camera, const RenderOptions& options) {
  return render_rows(camera, options, 0, options.height);
}

RenderResult TiledRenderer::render_rows(const Camera& camera, const RenderOptions& options, int row_begin,
                                        int row_end) {
  options.validate();
  camera.validate();
  if (row_begin < 0 || row_end > options.height || row_begin >= row_end)
    throw InvalidArgument("row range [" + std::to_string(row_begin) + ", " + std::to_string(row_end) +
                          ") is empty or outside the image's " + std::to_string(options.height) + " rows");
  const int rows = row_end - row_begin;
  Impl& m = *impl_;
  for (auto& d : m.devices)
    if (!d.renderer) throw InvalidArgument("a tiled render needs load_volume() first");
  const int n = static_cast<int>(m.devices.size());
  // What the frame needs once per device (the gradient volume), made side by side before the
  // frame's clock starts and reported apart, as Renderer::render reports it.
  auto prepared = std::chrono::steady_clock::now();
  std::vector<double> made(n, 0.0);  // each device's gradient-volume seconds (0: none made)
  {
    std::vector<std::thread> preparing;
    std::mutex failure_lock;
    std::exception_ptr failure;
    for (int i = 0; i < n; ++i)
      preparing.emplace_back([&, i] {
        try {
          made[i] = m.devices[i].renderer->prepare(options);
        } catch (...) {
          std::lock_guard<std::mutex> lock(failure_lock);
          if (!failure) failure = std::current_exception();
        }
      });
    for (auto& t : preparing) t.join();
    if (failure) std::rethrow_exception(failure);
  }
  const double prepare_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - prepared).count();
  auto start = std::chrono::steady_clock::now();
  // Bands small enough that the last ones even out the devices' finishing times, large enough
  // that a launch's overhead stays small.
  const int band = std::max(4, rows / (8 * n));
  RenderResult r;
  r.color = Image(options.width, rows, 4);
  r.depth = Image(options.width, rows, 1);
  if (options.surface_outputs) {
    r.hits = Image(options.width, rows, 3);
    r.gradients = Image(options.width, rows, 3);
  }
  m.rows.assign(n, 0);
  std::atomic<int> next{row_begin};
  std::mutex failure_lock, progress_lock, counts_lock;  // counts_lock: r.counts
  std::exception_ptr failure;
  int rows_done = 0;  // under progress_lock

  auto copy_rows = [](Image& into, const Image& band_image, int row0) {
    std::copy(band_image.pixels.begin(), band_image.pixels.end(), into.pixels.begin() + into.offset(0, row0));
  };
  auto work = [&](int device) {
    try {
      for (;;) {
        int row0 = next.fetch_add(band);
        if (row0 >= row_end) return;
        int row1 = std::min(row_end, row0 + band);
        RenderResult part = m.devices[device].renderer->render_rows(camera, options, row0, row1);
        copy_rows(r.color, part.color, row0 - row_begin);  // disjoint rows: no lock needed
        copy_rows(r.depth, part.depth, row0 - row_begin);
        if (options.surface_outputs) {
          copy_rows(r.hits, part.hits, row0 - row_begin);
          copy_rows(r.gradients, part.gradients, row0 - row_begin);
        }
        m.rows[device] += row1 - row0;
        if (options.count_samples) {
          std::lock_guard<std::mutex> lock(counts_lock);
          r.counts += part.counts;
        }
        if (options.progress) {
          std::lock_guard<std::mutex> lock(progress_lock);
          rows_done += row1 - row0;
          options.progress(static_cast<double>(rows_done) / rows);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_lock);
      if (!failure) failure = std::current_exception();
      next = row_end;  // stop the others early
    }
  };
  std::vector<std::thread> threads;
  for (int i = 1; i < n; ++i) threads.emplace_back(work, i);
  work(0);
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The wall time of making them side by side (0 once they exist), as a single Renderer reports it.
  if (std::any_of(made.begin(), made.end(), [](double t) { return t > 0.0; })) r.gradient_volume_seconds = prepare_seconds;
  return r;
}

}  // namespace bccspline
