add_library(bccspline
  src/context.cpp
  src/fft_plan.cpp
  src/filter.cpp
  src/reconstruct.cpp
  src/reference.cpp
  src/tabulate.cpp
  src/table_layout.cpp
  src/truncated_octahedron.cpp
  src/version.cpp
  src/volume.cpp
  $<TARGET_OBJECTS:bccspline_kernels>
)
add_library(bccspline::bccspline ALIAS bccspline)
target_include_directories(bccspline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bccspline PRIVATE OpenCL::OpenCL clFFT Threads::Threads)
target_compile_definitions(bccspline PRIVATE BCCSPLINE_VERSION="${PROJECT_VERSION}")
target_compile_options(bccspline PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(bccspline PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
