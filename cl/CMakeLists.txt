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
    signals.cl
    raycast.cl
    prefilter.cl
    gradient.cl)
