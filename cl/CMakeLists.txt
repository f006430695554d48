# Every OpenCL C source of the library, embedded into libbccspline as
# bccspline::kernels::<name> (cmake/kernel_sources.cmake); the header kernel_sources.hpp
# declares them. common.clh is the shared header prepended to every program. exact/ holds the
# exact method's kernels: exact_cc.clh written by hand, exact/generated/ the forms written by
# scripts/exact/generate.py (exact_bcc2.clh is about 1 MB); a program of the exact method gets
# the one header of its filter (lib/src/exact/exact_program.hpp), or for a data-driven
# filter exact_data.clh, which evaluates it from the data array the host uploads.
include(${PROJECT_SOURCE_DIR}/cmake/kernel_sources.cmake)
# The generated exact forms, whatever scripts/exact/generate.py has written there.
file(GLOB exact_generated_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exact/generated/exact_*.clh)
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
    gradient_volume.cl
    prefilter.cl
    gradient.cl
    reconstruct_exact.cl
    reconstruct_exact_double.cl
    exact/exact_reconstruct.clh
    exact/exact_cc.clh
    exact/exact_pointfold.clh
    exact/exact_pointfold_data.clh
    ${exact_generated_headers}
    exact/exact_data.clh)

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
