// Ray casting: cameras, render options, the rendered image and the angular-error image; image
// files.
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>
#include <optional>

namespace bccspline::python {
namespace {

py::array_t<float> image_array(Image&& image) {
  std::vector<py::ssize_t> shape{image.height, image.width};
  if (image.channels != 1) shape.push_back(image.channels);
  return hand_over(std::move(image.pixels), shape);
}

Image image_from(const py::array_t<float, py::array::c_style>& pixels) {
  if (pixels.ndim() != 2 && pixels.ndim() != 3)
    throw InvalidArgument("an image is an array of shape (height, width) or (height, width, channels)");
  const int channels = pixels.ndim() == 3 ? static_cast<int>(pixels.shape(2)) : 1;
  if (channels < 1 || channels > 4) throw InvalidArgument("an image has 1 to 4 channels, got " + std::to_string(channels));
  Image image(static_cast<int>(pixels.shape(1)), static_cast<int>(pixels.shape(0)), channels);
  std::memcpy(image.pixels.data(), pixels.data(), image.pixels.size() * sizeof(float));
  return image;
}

std::string projection_name(Projection p) { return p == Projection::perspective ? "perspective" : "orthographic"; }
Projection parse_projection(const std::string& name) {
  if (name == "perspective") return Projection::perspective;
  if (name == "orthographic" || name == "ortho") return Projection::orthographic;
  throw InvalidArgument("projection expects perspective or orthographic, got '" + name + "'");
}

using BoxCorners = std::pair<Vec3, Vec3>;  // (lo, hi)

// One frame, as bccspline render makes it: tabulate (or take `tables`, made beforehand for this
// filter and table size), prefilter, cast; for an analytic signal in isosurface mode also the
// angular error of the gradients against the signal's exact ones. `bounds`, `sample_box`,
// `termination`, `background` and `clamp` are those of RenderOptions (a part of a frame for a
// compositor: bccspline.dask.render); `interruptible` below.
py::tuple render_frame(SharedContext context, const VolumeHandle& volume, py::handle filter_arg, const Camera& camera,
                       int width, int height, const std::string& mode, std::optional<double> iso, double step,
                       std::optional<std::vector<std::array<double, 5>>> transfer,
                       std::optional<std::string> transfer_file, bool skipping, const std::string& gradient,
                       const std::string& method_name, const std::string& prefilter_name,
                       const std::string& boundary_name, int table_size, bool error_image, std::uint32_t jitter, std::optional<BoxCorners> bounds,
                       std::optional<BoxCorners> sample_box, double termination, std::array<float, 3> background,
                       bool clamp, const TablesHandle* tables, bool interruptible) {
  const Filter filter = filter_from(filter_arg);
  check_lattice(filter, volume.volume);
  const TableOptions table_options = table_options_of(table_size);
  if (tables && (tables->filter.name() != filter.name() || tables->table_size != table_size))
    throw InvalidArgument("the kernel tables lent to render are of " + tables->filter.name() + " at " +
                          std::to_string(tables->table_size) + ", the frame's of " + filter.name() + " at " +
                          std::to_string(table_size));
  const Prefilter prefilter_kind = parse_prefilter(prefilter_name);
  const Boundary boundary = parse_boundary(boundary_name);
  const bool coefficients_needed = prefilter_kind != Prefilter::none || boundary == Boundary::extrapolate;
  const bool analytic = !volume.signal.empty();
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.mode = parse_render_mode(mode);
  options.step = step;
  options.empty_space_skipping = skipping;
  options.gradient = parse_shading_gradient(gradient);
  if (options.gradient == ShadingGradient::analytic && filter.piecewise_constant())
    throw InvalidArgument("gradient='analytic': " + filter.name() +
                          " is an indicator, whose gradient is zero wherever it exists: use central differences");
  const KernelMethod requested = parse_kernel_method(method_name);
  resolve_render_method(filter, requested, options.mode, options.gradient);  // bad input before device work
  if ((transfer || transfer_file) && options.mode != RenderMode::dvr)
    throw InvalidArgument("a transfer function applies to mode='dvr' only");
  if (transfer) {
    for (const auto& row : *transfer) options.transfer.points.push_back({row[0], {row[1], row[2], row[3]}, row[4]});
  } else if (transfer_file) {
    options.transfer = TransferFunction::read(*transfer_file);
  }
  std::optional<Signal> signal;
  if (iso) options.iso_value = *iso;
  if (analytic) signal = Signal::parse(volume.signal);
  // bccspline render's defaults (study/render_defaults.hpp).
  apply_render_defaults(options, signal ? &*signal : nullptr, analytic ? nullptr : &volume.volume, iso.has_value(),
                        transfer || transfer_file, "iso=");
  if (error_image && !analytic)
    throw InvalidArgument("the angular-error image needs a volume of an analytic signal (sample_signal): "
                          "it compares with the signal's exact gradient");
  if (error_image && options.mode != RenderMode::isosurface)
    throw InvalidArgument("the angular-error image needs mode='iso'");
  options.surface_outputs = error_image;
  options.jitter_seed = jitter;
  if (bounds) options.bounds = Box{bounds->first, bounds->second};  // the signal's [−1, 1]³ otherwise
  // Extrapolated coefficients reach beyond the samples' box, which stays the box rays cross.
  if (!options.bounds && boundary == Boundary::extrapolate) options.bounds = volume_box(volume.volume);
  if (sample_box) options.sample_box = Box{sample_box->first, sample_box->second};
  options.termination_opacity = termination;
  options.background = background;
  options.clamp_color = clamp;
  // With `interruptible`, the frame is cast in bands of rows (about 20; the same rays, so the same
  // image), and between two bands the interpreter's pending signals are handled: Ctrl-C raises
  // KeyboardInterrupt within a band instead of at the end of the frame. A part of a frame cast by
  // a Dask task, where no signal arrives, takes one launch instead of twenty.
  if (interruptible)
    options.progress = [](double) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    };
  options.validate();
  camera.validate();

  RenderResult frame;
  Image angles;
  {
    DeviceWork work(*context);
    Context& c = context->context;
    const KernelMethod method = resolve_render_method(c, filter, requested, options.mode, options.gradient);
    std::optional<KernelTable> made;
    if (method == KernelMethod::table && !tables) made.emplace(tabulate(c, filter, table_options));
    const KernelTable* table = method != KernelMethod::table ? nullptr : tables ? &tables->table : &*made;
    // The samples are prefiltered as they are given (bccspline render --signal widens an analytic
    // signal's grid by the prefilter's margin first; here the caller chose the volume).
    Volume coefficients = !coefficients_needed ? Volume{}
                          : table ? prefilter(c, volume.volume, *table, prefilter_kind, boundary)
                                  : prefilter(c, volume.volume, filter, prefilter_kind, boundary);
    const Volume& data = coefficients_needed ? coefficients : volume.volume;
    Renderer renderer = table ? Renderer(c, *table, data) : Renderer(c, filter, data, KernelMethod::exact);
    frame = renderer.render(camera, options);
    if (error_image) angles = angular_error_image(c, frame, *signal);
  }
  py::object angle_array = error_image ? py::object(image_array(std::move(angles))) : py::none();
  return py::make_tuple(image_array(std::move(frame.color)), angle_array, image_array(std::move(frame.depth)));
}

}  // namespace

void bind_render(py::module_& m) {
  py::class_<Camera>(m, "Camera",
                     "A perspective (pinhole) or orthographic camera in world coordinates. Perspective: rays start "
                     "at position and the image spans fov degrees vertically; orthographic: parallel rays from the "
                     "image plane through position, the image spans view_height world units vertically.")
      .def(py::init([](const std::string& projection, Vec3 position, Vec3 look_at, Vec3 up, double fov,
                       double view_height) {
             Camera c;
             c.projection = parse_projection(projection);
             c.position = position;
             c.look_at = look_at;
             c.up = up;
             c.fov_deg = fov;
             c.view_height = view_height;
             c.validate();
             return c;
           }),
           py::arg("projection") = "perspective", py::arg("position") = Vec3{0.0, 0.0, 6.0},
           py::arg("look_at") = Vec3{0.0, 0.0, 0.0}, py::arg("up") = Vec3{0.0, 1.0, 0.0}, py::arg("fov") = 35.0,
           py::arg("view_height") = 3.2)
      .def_property(
          "projection", [](const Camera& c) { return projection_name(c.projection); },
          [](Camera& c, const std::string& name) { c.projection = parse_projection(name); })
      .def_readwrite("position", &Camera::position)
      .def_readwrite("look_at", &Camera::look_at)
      .def_readwrite("up", &Camera::up)
      .def_readwrite("fov", &Camera::fov_deg, "Perspective: the vertical field of view in degrees.")
      .def_readwrite("view_height", &Camera::view_height, "Orthographic: the image's height in world units.")
      .def_static("orbit", &Camera::orbit, py::arg("azimuth"), py::arg("elevation"), py::arg("distance"),
                  py::arg("target") = Vec3{0.0, 0.0, 0.0},
                  "A perspective camera on a sphere around target: azimuth in the xy plane from +x towards +y, "
                  "elevation towards +z (z is up), in degrees.")
      .def("validate", &Camera::validate)
      // By its fields: pickle, copy.deepcopy, process pools.
      .def(py::pickle(
          [](const Camera& c) {
            return py::make_tuple(projection_name(c.projection), c.position, c.look_at, c.up, c.fov_deg, c.view_height);
          },
          [](const py::tuple& t) {
            if (t.size() != 6) throw InvalidArgument("a pickled Camera holds six fields");
            Camera c;
            c.projection = parse_projection(t[0].cast<std::string>());
            c.position = t[1].cast<Vec3>();
            c.look_at = t[2].cast<Vec3>();
            c.up = t[3].cast<Vec3>();
            c.fov_deg = t[4].cast<double>();
            c.view_height = t[5].cast<double>();
            return c;
          }))
      .def("__repr__", [](const Camera& c) {
        auto v = [](const Vec3& p) {
          return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
        };
        return "Camera(projection='" + projection_name(c.projection) + "', position=" + v(c.position) +
               ", look_at=" + v(c.look_at) + ", up=" + v(c.up) + ", fov=" + std::to_string(c.fov_deg) +
               ", view_height=" + std::to_string(c.view_height) + ")";
      });
  // bccspline render's camera options, by the same rules (study/camera_placement.hpp).
  m.def(
      "place_camera",
      [](std::optional<std::string> projection, std::optional<Vec3> position, std::optional<Vec3> look_at,
         std::optional<Vec3> up, std::optional<double> azimuth, std::optional<double> elevation,
         std::optional<double> distance, std::optional<double> fov, std::optional<double> view_height,
         std::optional<std::pair<Vec3, Vec3>> frame) {
        const CameraPlacement p{projection, position, look_at, up, azimuth, elevation, distance, fov, view_height};
        return place_camera(p, frame ? std::optional<Box>(Box{frame->first, frame->second}) : std::nullopt);
      },
      py::arg("projection"), py::arg("position"), py::arg("look_at"), py::arg("up"), py::arg("azimuth"),
      py::arg("elevation"), py::arg("distance"), py::arg("fov"), py::arg("view_height"), py::arg("frame"));

  m.def("render", &render_frame, py::arg("context"), py::arg("volume"), py::arg("filter"), py::arg("camera"),
        py::arg("width"), py::arg("height"), py::arg("mode"), py::arg("iso"), py::arg("step"), py::arg("transfer"),
        py::arg("transfer_file"), py::arg("skipping"), py::arg("gradient"), py::arg("method"), py::arg("prefilter"),
        py::arg("boundary"), py::arg("table_size"), py::arg("error_image"), py::arg("jitter"), py::arg("bounds"), py::arg("sample_box"),
        py::arg("termination"), py::arg("background"), py::arg("clamp"), py::arg("tables").none(true),
        py::arg("interruptible"));

  // TransferFunction::from_histogram of counts made elsewhere (bccspline.dask counts a chunked
  // volume's chunk by chunk with histogram_counts), as the control points render() takes.
  m.def(
      "transfer_from_histogram",
      [](const std::vector<double>& counts, double min, double max) {
        std::vector<std::array<double, 5>> rows;
        for (const auto& p : TransferFunction::from_histogram(counts, min, max).points)
          rows.push_back({p.value, p.color[0], p.color[1], p.color[2], p.opacity});
        return rows;
      },
      py::arg("counts"), py::arg("min"), py::arg("max"));
  m.def(
      "histogram_counts",
      [](const py::array_t<float, py::array::c_style | py::array::forcecast>& samples, double min, double max) {
        std::vector<double> counts(TransferFunction::kHistogramBins, 0.0);
        TransferFunction::count_histogram(samples.data(), static_cast<std::size_t>(samples.size()), min, max, counts);
        return counts;
      },
      py::arg("samples"), py::arg("min"), py::arg("max"));

  // The kernel method render() takes for this filter, mode and gradient on the context's device
  // (resolve_render_method): bccspline.dask lends its tasks' renders a kernel table only where
  // it is the table method.
  m.def(
      "resolve_render_method",
      [](SharedContext context, py::handle filter_arg, const std::string& method, const std::string& mode,
         const std::string& gradient) {
        const Filter filter = filter_from(filter_arg);
        const KernelMethod requested = parse_kernel_method(method);
        const RenderMode render_mode = parse_render_mode(mode);
        const ShadingGradient shading = parse_shading_gradient(gradient);
        DeviceWork work(*context);  // the choice may measure the methods on the device
        return to_string(resolve_render_method(context->context, filter, requested, render_mode, shading));
      },
      py::arg("context"), py::arg("filter"), py::arg("method"), py::arg("mode"), py::arg("gradient"));

  m.def(
      "error_statistics",
      [](const py::array_t<float, py::array::c_style>& angles) {
        ErrorStatistics s = error_statistics(image_from(angles));
        py::dict d;
        d["hits"] = s.hits;
        d["mean_deg"] = s.mean_deg;
        d["p95_deg"] = s.p95_deg;
        return d;
      },
      py::arg("angles").noconvert());
  m.attr("image_files") = py::bool_(BCCSPLINE_WITH_IMAGE_IO != 0);
#if BCCSPLINE_WITH_IMAGE_IO
  m.def("read_image", [](const std::string& path) {
    Image image;
    {
      py::gil_scoped_release release;
      image = read_image(path);
    }
    return image_array(std::move(image));
  });
  m.def(
      "write_image",
      [](const std::string& path, const py::array_t<float, py::array::c_style>& pixels) {
        Image image = image_from(pixels);
        py::gil_scoped_release release;
        write_image(path, image);
      },
      py::arg("path"), py::arg("pixels").noconvert());
#endif
}

}  // namespace bccspline::python
