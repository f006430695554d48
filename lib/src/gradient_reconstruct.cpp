#include "bccspline/gradient_reconstruct.hpp"

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "context_impl.hpp"
#include "gradient_program.hpp"

namespace bccspline {

struct GradientReconstructor::Impl {
  Context::Impl* cl = nullptr;
  std::string options;
  cl::Buffer volume;
  cl::Buffer derivative;
  cl_int4 dims{};
  cl_float4 origin_h{};
  float inv_spacing = 0.0f;
  int half_res = 0;
  int plane_size = 0;
};

GradientReconstructor::GradientReconstructor(Context& context, const DerivativeTable& derivative,
                                             const Volume& volume)
    : impl_(std::make_unique<Impl>()) {
  volume.validate();
  if (derivative.filter.lattice() != volume.lattice)
    throw Error("filter " + derivative.filter.name() + " reconstructs " + to_string(derivative.filter.lattice()) +
                " data, but the volume is " + to_string(volume.lattice));
  if (derivative.values.size() != derivative.layout.size())
    throw Error("the derivative table of " + derivative.filter.name() + " has " +
                std::to_string(derivative.values.size()) + " values where its layout needs " +
                std::to_string(derivative.layout.size()));
  Impl& m = *impl_;
  m.cl = &context.impl();
  m.options = detail::gradient_build_options(derivative.filter);
  m.volume = m.cl->buffer(CL_MEM_READ_ONLY, volume.samples.size() * sizeof(float), "the volume samples",
                          volume.samples.data());
  m.derivative = m.cl->buffer(CL_MEM_READ_ONLY, derivative.bytes(), "the derivative table of " + derivative.filter.name(),
                              derivative.values.data());
  m.dims = {{volume.dims[0], volume.dims[1], volume.dims[2], 0}};
  m.origin_h = {{static_cast<float>(volume.origin[0]), static_cast<float>(volume.origin[1]),
                 static_cast<float>(volume.origin[2]), static_cast<float>(volume.spacing)}};
  m.inv_spacing = static_cast<float>(1.0 / derivative.layout.spacing());
  m.half_res = derivative.layout.resolution() / 2;
  m.plane_size = static_cast<int>(derivative.layout.plane_size());
}

GradientReconstructor::~GradientReconstructor() = default;
GradientReconstructor::GradientReconstructor(GradientReconstructor&&) noexcept = default;
GradientReconstructor& GradientReconstructor::operator=(GradientReconstructor&&) noexcept = default;

std::vector<Point> GradientReconstructor::gradients(const std::vector<Point>& points) {
  if (points.size() > 0xffffffffu) throw Error("too many points for one reconstruction call");
  std::vector<Point> out(points.size());
  if (points.empty()) return out;
  Impl& m = *impl_;
  cl::Kernel k = m.cl->kernel("gradient.cl", kernels::gradient_cl, m.options, "reconstruct_analytic_gradients");
  cl::Buffer in = m.cl->buffer(CL_MEM_READ_ONLY, points.size() * sizeof(Point), "the query points", points.data());
  cl::Buffer result = m.cl->buffer(CL_MEM_WRITE_ONLY, out.size() * sizeof(Point), "the analytic gradients");
  k.setArg(0, m.volume);
  k.setArg(1, m.dims);
  k.setArg(2, m.origin_h);
  k.setArg(3, m.derivative);
  k.setArg(4, m.inv_spacing);
  k.setArg(5, m.half_res);
  k.setArg(6, m.plane_size);
  k.setArg(7, in);
  k.setArg(8, result);
  k.setArg(9, static_cast<cl_uint>(points.size()));
  // PoCL runs no non-uniform work-groups: pad to a multiple of 64 (the kernel skips g ≥ count).
  const std::size_t group = 64, global = (points.size() + group - 1) / group * group;
  detail::check(m.cl->queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global)),
                "running reconstruct_analytic_gradients");
  detail::check(m.cl->queue.enqueueReadBuffer(result, CL_TRUE, 0, out.size() * sizeof(Point), out.data()),
                "reading the analytic gradients");
  return out;
}

}  // namespace bccspline
