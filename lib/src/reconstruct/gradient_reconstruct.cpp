#include "bccspline/gradient_reconstruct.hpp"

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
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
  const cl::NDRange range = detail::point_range(points.size());
  std::vector<Point> out(points.size());
  if (points.empty()) return out;
  Impl& m = *impl_;
  cl::Kernel k = m.cl->kernel(kernels::gradient_cl, m.options, "reconstruct_analytic_gradients");
  cl::Buffer in = m.cl->buffer(CL_MEM_READ_ONLY, points.size() * sizeof(Point), "the query points", points.data());
  cl::Buffer result = m.cl->buffer(CL_MEM_WRITE_ONLY, out.size() * sizeof(Point), "the analytic gradients");
  k.setArg(0, m.volume.samples);
  k.setArg(1, m.volume.dims);
  k.setArg(2, m.volume.origin_h);
  k.setArg(3, m.derivative);
  k.setArg(4, m.inv_spacing);
  k.setArg(5, m.half_res);
  k.setArg(6, m.plane_size);
  k.setArg(7, in);
  k.setArg(8, result);
  k.setArg(9, static_cast<cl_uint>(points.size()));
  detail::check(m.cl->queue.enqueueNDRangeKernel(k, cl::NullRange, range),
                "running reconstruct_analytic_gradients");
  detail::check(m.cl->queue.enqueueReadBuffer(result, CL_TRUE, 0, out.size() * sizeof(Point), out.data()),
                "reading the analytic gradients");
  return out;
}

}  // namespace bccspline
