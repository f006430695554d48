#include "bccspline/gradient_reconstruct.hpp"

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
#include "device/launch.hpp"
#include "filter/gradient_program.hpp"

namespace bccspline {

struct GradientReconstructor::Impl {
  Context::Impl* cl = nullptr;
  std::string options;
  detail::DeviceVolume volume;
  cl::Buffer derivative;
  float inv_spacing = 0.0f;
  int half_res = 0;
  int plane_size = 0;
};

GradientReconstructor::GradientReconstructor(Context& context, const DerivativeTable& derivative,
                                             const Volume& volume)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.cl = &detail::impl_of(context);
  m.volume = detail::DeviceVolume(*m.cl, volume, derivative.filter);
  if (derivative.values.size() != derivative.layout.size())
    throw InvalidArgument("the derivative table of " + derivative.filter.name() + " has " +
                std::to_string(derivative.values.size()) + " values where its layout needs " +
                std::to_string(derivative.layout.size()));
  m.options = detail::gradient_build_options(derivative.filter);
  m.derivative = m.cl->buffer(CL_MEM_READ_ONLY, derivative.bytes(), "the derivative table of " + derivative.filter.name(),
                              derivative.values.data());
  m.inv_spacing = static_cast<float>(1.0 / derivative.layout.spacing());
  m.half_res = derivative.layout.resolution() / 2;
  m.plane_size = static_cast<int>(derivative.layout.plane_size());
}

GradientReconstructor::~GradientReconstructor() = default;
GradientReconstructor::GradientReconstructor(GradientReconstructor&&) noexcept = default;
GradientReconstructor& GradientReconstructor::operator=(GradientReconstructor&&) noexcept = default;

std::vector<Point> GradientReconstructor::gradients(const std::vector<Point>& points) {
  Impl& m = *impl_;
  return detail::run_over_points<Point>(*m.cl, {kernels::gradient_cl, m.options, "reconstruct_analytic_gradients"},
                                        points, 1, "the analytic gradients", m.volume.samples, m.volume.dims,
                                        m.volume.origin_h, m.derivative, m.inv_spacing, m.half_res, m.plane_size);
}

}  // namespace bccspline
