// The precise mode on the device (precise.hpp, PreciseDeviceReconstructor): the double form of
// the exact method's headers, summed in double by cl/reconstruct_exact_double.cl.
#include "bccspline/precise.hpp"

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/launch.hpp"
#include "filter/lattice_check.hpp"
#include "exact/exact_program.hpp"

namespace bccspline {

bool device_precise_filter(const Context& context, const Filter& filter) {
  return filter.has_exact_method() && !filter.has_exact_spatial_form() && !filter.piecewise_constant() &&
         context.device().double_precision;
}

struct PreciseDeviceReconstructor::Impl {
  Context::Impl* cl = nullptr;
  detail::ExactProgram exact;
  cl::Buffer samples;
  cl_int4 dims{};
  cl_double4 origin_h{};
};

PreciseDeviceReconstructor::PreciseDeviceReconstructor(Context& context, const Filter& filter,
                                                       const PreciseVolume& volume)
    : impl_(std::make_unique<Impl>()) {
  if (!filter.has_exact_method() || filter.piecewise_constant() || filter.family() == Filter::Family::tensor_bspline)
    throw InvalidArgument("the precise mode on the device needs a BCC filter with an exact piecewise-polynomial form "
                          "(bcc1, bcc2, bcc3, box-linear, box-cubic), not " + filter.name());
  if (!context.device().double_precision)
    throw DeviceError("the device '" + context.device().device + "' has no double precision (cl_khr_fp64)",
                      CL_INVALID_DEVICE);
  detail::require_lattice(filter, volume.lattice, "precise mode: ");
  for (int a = 0; a < 3; ++a)
    if (volume.dims[a] < 1) throw InvalidArgument("precise mode: the volume is empty");
  if (volume.samples.size() != static_cast<std::size_t>(volume.dims[0]) * volume.dims[1] * volume.dims[2] * volume.sublattices())
    throw InvalidArgument("precise mode: the volume's sample count does not match its dimensions");
  Impl& m = *impl_;
  m.cl = &detail::impl_of(context);
  m.exact = detail::exact_program(*m.cl, filter, true);
  m.samples = m.cl->buffer(CL_MEM_READ_ONLY, volume.samples.size() * sizeof(double), "the volume samples (double)",
                           volume.samples.data());
  m.dims = {{volume.dims[0], volume.dims[1], volume.dims[2], 0}};
  m.origin_h = {{volume.origin[0], volume.origin[1], volume.origin[2], volume.spacing}};
}

PreciseDeviceReconstructor::~PreciseDeviceReconstructor() = default;
PreciseDeviceReconstructor::PreciseDeviceReconstructor(PreciseDeviceReconstructor&&) noexcept = default;
PreciseDeviceReconstructor& PreciseDeviceReconstructor::operator=(PreciseDeviceReconstructor&&) noexcept = default;

std::vector<double> PreciseDeviceReconstructor::values(const std::vector<Point>& points) {
  Impl& m = *impl_;
  return detail::run_over_points<double>(*m.cl, {kernels::reconstruct_exact_double_cl, m.exact.options, "exact_values_double",
                                                 &m.exact.headers},
                                         points, 1, "the precise values", m.samples, m.dims, m.origin_h,
                                         m.exact.data_double);
}

std::pair<std::vector<double>, std::vector<std::array<double, 3>>> PreciseDeviceReconstructor::values_and_gradients(
    const std::vector<Point>& points) {
  Impl& m = *impl_;
  std::vector<double> flat = detail::run_over_points<double>(
      *m.cl, {kernels::reconstruct_exact_double_cl, m.exact.options, "exact_values_gradients_double",
                &m.exact.headers},
      points, 4, "the precise values and gradients", m.samples, m.dims, m.origin_h, m.exact.data_double);
  std::vector<double> values(points.size());
  std::vector<std::array<double, 3>> gradients(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    values[i] = flat[4 * i];
    gradients[i] = {flat[4 * i + 1], flat[4 * i + 2], flat[4 * i + 3]};
  }
  return {std::move(values), std::move(gradients)};
}

}  // namespace bccspline
