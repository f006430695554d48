add_library(bccspline
  src/context.cpp
  src/derivative_layout.cpp
  src/error_figures.cpp
  src/fft_plan.cpp
  src/fft_tabulation.cpp
  src/filter.cpp
  src/gradient_reconstruct.cpp
  src/reconstruct.cpp
  src/precise.cpp
  src/reference.cpp
  src/reference_derivative.cpp
  src/resample.cpp
  src/signal.cpp
  src/tabulate.cpp
  src/tabulate_derivative.cpp
  src/table_cache.cpp
  src/table_layout.cpp
  src/truncated_octahedron.cpp
  src/version.cpp
  src/volume.cpp
  src/volume_io.cpp
  src/volume_io_nifti.cpp
  src/volume_io_nrrd.cpp
  src/volume_io_raw.cpp
  src/atomic_file.cpp
  src/block_range.cpp
  src/camera.cpp
  src/contact_sheet.cpp
  src/image_io.cpp
  src/render.cpp
  src/prefilter.cpp
  src/prefilter_interpolate.cpp
  src/prefilter_precise.cpp
  src/prefilter_quasi.cpp
  src/prefilter_taps.cpp
  src/tiled_render.cpp
  src/transfer_function.cpp
  $<TARGET_OBJECTS:bccspline_kernels>
)
add_library(bccspline::bccspline ALIAS bccspline)
target_include_directories(bccspline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bccspline PRIVATE OpenCL::OpenCL clFFT Threads::Threads)
# Header-only, used inside the library only: not part of the exported link interface.
target_link_libraries(bccspline PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# Volume files (volume_io.hpp): niftilib, teem, zlib; private, no public header includes them.
include(${PROJECT_SOURCE_DIR}/cmake/volume_io_deps.cmake)
target_include_directories(bccspline SYSTEM PRIVATE ${BCCSPLINE_VOLUME_IO_INCLUDE_DIRS})
target_link_libraries(bccspline PRIVATE ${BCCSPLINE_VOLUME_IO_LIBRARIES})
# Image files (image_io.hpp) through OpenImageIO; private, no public header includes it.
target_link_libraries(bccspline PRIVATE PkgConfig::OIIO)
target_compile_definitions(bccspline PRIVATE BCCSPLINE_VERSION="${PROJECT_VERSION}")
target_compile_options(bccspline PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(bccspline PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# --- Installation -------------------------------------------------------------------------
# The kernels' object files are part of libbccspline itself ($<TARGET_OBJECTS> above), so
# bccspline_kernels is neither installed nor exported.
include(CMakePackageConfigHelpers)
set(BCCSPLINE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/bccspline" CACHE STRING
    "Where bccsplineConfig.cmake and its companions are installed (relative to the prefix)")
mark_as_advanced(BCCSPLINE_INSTALL_CMAKEDIR)

install(TARGETS bccspline EXPORT bccsplineTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Runtime NAMELINK_COMPONENT Development
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
install(DIRECTORY include/bccspline DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  COMPONENT Development FILES_MATCHING PATTERN "*.hpp")
install(EXPORT bccsplineTargets NAMESPACE bccspline:: FILE bccsplineTargets.cmake
  DESTINATION ${BCCSPLINE_INSTALL_CMAKEDIR} COMPONENT Development)

# A static libbccspline leaves its private dependencies to the final link: the exported target
# names them as $<LINK_ONLY:...>, and bccsplineConfig.cmake then has to find them.
get_target_property(_bccspline_type bccspline TYPE)
if(_bccspline_type STREQUAL "STATIC_LIBRARY")
  set(BCCSPLINE_STATIC ON)
else()
  set(BCCSPLINE_STATIC OFF)
endif()
configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/bccsplineConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/bccsplineConfig.cmake
  INSTALL_DESTINATION ${BCCSPLINE_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/bccsplineConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/bccsplineConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/bccsplineConfigVersion.cmake
  DESTINATION ${BCCSPLINE_INSTALL_CMAKEDIR} COMPONENT Development)

# pkg-config. The prefix is derived from ${pcfiledir}, so the file stays right when the tree is
# installed elsewhere than CMAKE_INSTALL_PREFIX (cmake --install --prefix, relocated packages);
# only absolute install directories are written as they are.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(BCCSPLINE_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(BCCSPLINE_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  file(RELATIVE_PATH _bccspline_pc_up "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
  string(REGEX REPLACE "/$" "" _bccspline_pc_up "${_bccspline_pc_up}")
  set(BCCSPLINE_PC_PREFIX "\${pcfiledir}/${_bccspline_pc_up}")
  set(BCCSPLINE_PC_LIBDIR "\${exec_prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(BCCSPLINE_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(BCCSPLINE_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
# Only needed for `pkg-config --static`; empty where the C library has threads built in.
set(BCCSPLINE_PC_LIBS_PRIVATE "${CMAKE_THREAD_LIBS_INIT}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/bccspline.pc.in
  ${CMAKE_CURRENT_BINARY_DIR}/bccspline.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bccspline.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT Development)
