# Every OpenCL C source of the library, embedded into libbccspline as
# bccspline::kernels::<name> (cmake/kernel_sources.cmake); the header kernel_sources.hpp
# declares them. common.clh is the shared header prepended to every program.
include(${PROJECT_SOURCE_DIR}/cmake/kernel_sources.cmake)
bccspline_kernel_sources(bccspline_kernels
  NAMESPACE bccspline::kernels
  HEADER kernel_sources.hpp
  FILES
    common.clh
    spectrum.cl
    tabulate.cl
    octant_transform.cl
    table_lookup.cl
    reconstruct.cl
    lowpass.cl
    raycast.cl
    prefilter.cl
    gradient.cl)

# The kernels of the study library, embedded into libbccspline_study as
# bccspline::study_kernels::<name> (header study_kernel_sources.hpp). Its programs are built
# from common.clh (embedded again: the core's copy is hidden in libbccspline), the analytic test
# signals of study/signals.clh and one source (lib/src/study/native_device.hpp).
bccspline_kernel_sources(bccspline_study_kernels
  NAMESPACE bccspline::study_kernels
  HEADER study_kernel_sources.hpp
  FILES
    common.clh
    study/signals.clh
    study/signals.cl
    study/angular_error.cl)
