# Every .cl/.clh file here becomes a string constant bccspline::kernels::<name> in a static
# library linked into libbccspline.
set(BCCSPLINE_KERNEL_FILES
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
  gradient.cl
)
set(generated)
foreach(file IN LISTS BCCSPLINE_KERNEL_FILES)
  string(REGEX REPLACE "[^A-Za-z0-9]" "_" name "${file}")
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/${file} -DOUT=${out} -DNAME=${name}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_kernel.cmake
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${file}" ${PROJECT_SOURCE_DIR}/cmake/embed_kernel.cmake
    COMMENT "Embedding OpenCL source ${file}"
    VERBATIM)
  list(APPEND generated "${out}")
endforeach()
add_library(bccspline_kernels OBJECT ${generated})
