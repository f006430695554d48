#include "reconstruct/resident_reconstruction.hpp"

#include <chrono>

#include "device/launch.hpp"
#include "filter/filter_program.hpp"
#include "exact/exact_program.hpp"

namespace bccspline::detail {
namespace {

constexpr std::size_t kGroup = 64;

cl_int4 dims_of(const Volume& volume) { return {{volume.dims[0], volume.dims[1], volume.dims[2], 0}}; }

cl_float4 placement_of(const Volume& volume) {
  return {{static_cast<float>(volume.origin[0]), static_cast<float>(volume.origin[1]),
           static_cast<float>(volume.origin[2]), static_cast<float>(volume.spacing)}};
}

}  // namespace

struct ResidentReconstruction::Impl {
  Context::Impl* cl = nullptr;
  cl::Kernel kernel;
  // Kept alive while the kernel may run: setting a kernel argument does not retain the buffer.
  cl::Buffer volume, table, points, result;
  ExactProgram exact;  // the exact method's options, headers and data array
  std::size_t count = 0;

  void upload(const Volume& v, const std::vector<Point>& p) {
    count = p.size();
    volume = cl->buffer(CL_MEM_READ_ONLY, v.samples.size() * sizeof(float), "the volume", v.samples.data());
    points = cl->buffer(CL_MEM_READ_ONLY, p.size() * sizeof(Point), "the points", p.data());
    result = cl->buffer(CL_MEM_WRITE_ONLY, p.size() * sizeof(float), "the values");
  }
};

ResidentReconstruction::ResidentReconstruction(Context::Impl& cl, const KernelTable& table, const Volume& volume,
                                               const std::vector<Point>& points, const KernelSource* source,
                                               const char* kernel)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.cl = &cl;
  m.kernel = cl.kernel(source ? *source : kernels::reconstruct_cl, filter_build_options(table.filter), kernel);
  m.upload(volume, points);
  m.table = cl.buffer(CL_MEM_READ_ONLY, table.bytes(), "the kernel table", table.values.data());
  set_args(m.kernel, m.volume, dims_of(volume), placement_of(volume), m.table,
           static_cast<float>(1.0 / table.layout.spacing()), table.layout.resolution() / 2, m.points, m.result,
           static_cast<cl_uint>(points.size()));
}

ResidentReconstruction::ResidentReconstruction(Context::Impl& cl, const Filter& filter, const Volume& volume,
                                               const std::vector<Point>& points, const ExactData* data,
                                               bool per_neighbour)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.cl = &cl;
  m.exact = exact_program(cl, filter, false, data, per_neighbour ? ExactSum::per_neighbour : ExactSum::fastest);
  m.kernel = cl.kernel(kernels::reconstruct_exact_cl, m.exact.options, "exact_values", m.exact.headers);
  m.upload(volume, points);
  set_args(m.kernel, m.volume, dims_of(volume), placement_of(volume), m.exact.data, m.points, m.result,
           static_cast<cl_uint>(points.size()));
}

ResidentReconstruction::~ResidentReconstruction() = default;

double ResidentReconstruction::seconds_once() {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  const std::size_t items = (m.count + m.exact.points_per_item - 1) / m.exact.points_per_item;
  run(*m.cl, m.kernel, cl::NDRange((items + kGroup - 1) / kGroup * kGroup), cl::NDRange(kGroup),
      "reconstructing at resident points");
  check(m.cl->queue.finish(), "finishing the reconstruction at resident points");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<float> ResidentReconstruction::values() {
  std::vector<float> v(impl_->count);
  read(*impl_->cl, impl_->result, v, "the values");
  return v;
}

}  // namespace bccspline::detail
