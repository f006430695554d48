# Three targets, built from the same sources:
#   bccspline        the library (shared unless BUILD_SHARED_LIBS=OFF): core/, device/, filter/,
#                    table/, exact/, prefilter/, method/, reconstruct/, render/, io/ and the
#                    kernels of cl/. Symbols are hidden
#                    except the public API (BCCSPLINE_EXPORT on the namespace of each public header).
#   bccspline_study  the paper-study helpers over the public API: the analytic test signals and
#                    the kernels of cl/study/, the angular error of a rendered surface, the plain
#                    C++ reference path, error figures, contact sheets, the figures' camera
#                    (headers bccspline/study/).
#   bccspline_internal  a static library of both, internals reachable, for the tests and the
#                    bench only; never installed.
set(BCCSPLINE_CORE_SOURCES
  core/cache_directory.cpp
  core/version.cpp
  core/volume.cpp
  device/context.cpp
  device/device_measurements.cpp
  device/fft_plan.cpp
  filter/filter.cpp
  filter/filter_registry.cpp
  filter/frequency_response.cpp
  filter/truncated_octahedron.cpp
  table/derivative_layout.cpp
  table/exact_tabulation.cpp
  table/fft_tabulation.cpp
  table/table_cache.cpp
  table/table_layout.cpp
  table/tabulate.cpp
  table/tabulate_derivative.cpp
  exact/exact_data.cpp
  exact/exact_pointfold_data.cpp
  method/kernel_method.cpp
  method/method_measurement.cpp
  reconstruct/gradient_reconstruct.cpp
  reconstruct/precise.cpp
  reconstruct/precise_device.cpp
  prefilter/prefilter.cpp
  prefilter/boundary_extrapolate.cpp
  prefilter/lattice_convolution.cpp
  prefilter/prefilter_interpolate.cpp
  prefilter/prefilter_precise.cpp
  prefilter/prefilter_quasi.cpp
  prefilter/prefilter_taps.cpp
  reconstruct/reconstruct.cpp
  reconstruct/resample.cpp
  reconstruct/resident_reconstruction.cpp
  render/block_range.cpp
  render/camera.cpp
  render/gradient_volume.cpp
  render/dvr_method_measurement.cpp
  render/render.cpp
  render/tiled_render.cpp
  render/transfer_function.cpp
  io/atomic_file.cpp
  io/temporary_file.cpp
  io/image_io.cpp
  io/volume_io.cpp
  io/volume_io_nifti.cpp
  io/volume_io_nrrd.cpp
  io/volume_io_raw.cpp)
list(TRANSFORM BCCSPLINE_CORE_SOURCES PREPEND src/)
# The data forms of the exact kernels and the point-fold forms as data, whatever
# scripts/exact/generate.py has written there.
file(GLOB BCCSPLINE_EXACT_DATA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/exact/generated/exact_data_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/exact/generated/exact_pointfold_data_*.cpp)
list(APPEND BCCSPLINE_CORE_SOURCES ${BCCSPLINE_EXACT_DATA_SOURCES})
set(BCCSPLINE_STUDY_SOURCES
  study/angular_error.cpp
  study/camera_placement.cpp
  study/contact_sheet.cpp
  study/default_camera.cpp
  study/brain.cpp
  study/error_figures.cpp
  study/render_defaults.cpp
  study/reference.cpp
  study/reference_derivative.cpp
  study/signal.cpp
  study/spectrum_table.cpp)
list(TRANSFORM BCCSPLINE_STUDY_SOURCES PREPEND src/)

# The export macros (GenerateExportHeader): bccspline/export.hpp and bccspline/study/export.hpp.
include(GenerateExportHeader)
set(BCCSPLINE_GENERATED_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}/include" CACHE INTERNAL "")

include(${PROJECT_SOURCE_DIR}/cmake/volume_io_deps.cmake)
# Compile settings shared by the objects of both libraries.
function(bccspline_objects target)
  add_library(${target} OBJECT ${ARGN})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${BCCSPLINE_GENERATED_INCLUDE_DIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_include_directories(${target} SYSTEM PRIVATE ${BCCSPLINE_VOLUME_IO_INCLUDE_DIRS})
  target_link_libraries(${target} PRIVATE OpenCL::OpenCL clFFT Threads::Threads nlohmann_json::nlohmann_json
                        ${BCCSPLINE_IMAGE_IO_LIBRARIES} bccspline_kernels)
  target_compile_definitions(${target} PRIVATE BCCSPLINE_VERSION="${PROJECT_VERSION}"
                             BCCSPLINE_WITH_IMAGE_IO=$<BOOL:${BCCSPLINE_WITH_IMAGE_IO}>)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                        POSITION_INDEPENDENT_CODE ON)
endfunction()
bccspline_objects(bccspline_core_objects ${BCCSPLINE_CORE_SOURCES})
bccspline_objects(bccspline_study_objects ${BCCSPLINE_STUDY_SOURCES})
target_link_libraries(bccspline_study_objects PRIVATE bccspline_study_kernels)

add_library(bccspline $<TARGET_OBJECTS:bccspline_core_objects> $<TARGET_OBJECTS:bccspline_kernels>)
add_library(bccspline::bccspline ALIAS bccspline)
generate_export_header(bccspline BASE_NAME bccspline
  EXPORT_FILE_NAME ${BCCSPLINE_GENERATED_INCLUDE_DIR}/bccspline/export.hpp)
add_library(bccspline_study $<TARGET_OBJECTS:bccspline_study_objects> $<TARGET_OBJECTS:bccspline_study_kernels>)
add_library(bccspline::study ALIAS bccspline_study)
generate_export_header(bccspline_study BASE_NAME bccspline_study
  EXPORT_FILE_NAME ${BCCSPLINE_GENERATED_INCLUDE_DIR}/bccspline/study/export.hpp)
# The objects are compiled for the shared libraries' export side.
target_compile_definitions(bccspline_core_objects PRIVATE bccspline_EXPORTS)
target_compile_definitions(bccspline_study_objects PRIVATE bccspline_study_EXPORTS)
if(NOT BUILD_SHARED_LIBS)
  target_compile_definitions(bccspline_core_objects PUBLIC BCCSPLINE_STATIC_DEFINE)
  target_compile_definitions(bccspline_study_objects PUBLIC BCCSPLINE_STATIC_DEFINE BCCSPLINE_STUDY_STATIC_DEFINE)
endif()

foreach(target bccspline bccspline_study)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${BCCSPLINE_GENERATED_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  if(NOT BUILD_SHARED_LIBS)
    target_compile_definitions(${target} INTERFACE BCCSPLINE_STATIC_DEFINE BCCSPLINE_STUDY_STATIC_DEFINE)
  endif()
endforeach()
set_target_properties(bccspline_study PROPERTIES EXPORT_NAME study)
# Private: no public header includes OpenCL, clFFT, JSON, an image or a volume-file library.
target_link_libraries(bccspline PRIVATE OpenCL::OpenCL clFFT Threads::Threads ${BCCSPLINE_IMAGE_IO_LIBRARIES}
                      ${BCCSPLINE_VOLUME_IO_LIBRARIES})
# The study library runs its own kernels on a Context's native handles: OpenCL privately too.
target_link_libraries(bccspline_study PUBLIC bccspline PRIVATE OpenCL::OpenCL Threads::Threads
                      ${BCCSPLINE_IMAGE_IO_LIBRARIES})

# For the tests and the bench: everything in one static library, lib/src on the include path.
add_library(bccspline_internal STATIC EXCLUDE_FROM_ALL
  $<TARGET_OBJECTS:bccspline_core_objects> $<TARGET_OBJECTS:bccspline_study_objects>
  $<TARGET_OBJECTS:bccspline_kernels> $<TARGET_OBJECTS:bccspline_study_kernels>)
target_include_directories(bccspline_internal PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${BCCSPLINE_GENERATED_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src
  $<TARGET_PROPERTY:bccspline_kernels,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:bccspline_study_kernels,INTERFACE_INCLUDE_DIRECTORIES>)
target_include_directories(bccspline_internal SYSTEM PUBLIC ${BCCSPLINE_VOLUME_IO_INCLUDE_DIRS})
target_link_libraries(bccspline_internal PUBLIC OpenCL::OpenCL clFFT Threads::Threads ${BCCSPLINE_IMAGE_IO_LIBRARIES}
                      nlohmann_json::nlohmann_json ${BCCSPLINE_VOLUME_IO_LIBRARIES})
target_compile_definitions(bccspline_internal PUBLIC BCCSPLINE_STATIC_DEFINE BCCSPLINE_STUDY_STATIC_DEFINE)

# --- Installation -------------------------------------------------------------------------
# The kernels' object files are part of libbccspline and libbccspline_study themselves
# ($<TARGET_OBJECTS> above), so bccspline_kernels and bccspline_study_kernels are neither
# installed nor exported; nor is bccspline_internal.
include(CMakePackageConfigHelpers)
set(BCCSPLINE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/bccspline" CACHE STRING
    "Where bccsplineConfig.cmake and its companions are installed (relative to the prefix)")
mark_as_advanced(BCCSPLINE_INSTALL_CMAKEDIR)

install(TARGETS bccspline bccspline_study EXPORT bccsplineTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Runtime NAMELINK_COMPONENT Development
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
install(DIRECTORY include/bccspline ${BCCSPLINE_GENERATED_INCLUDE_DIR}/bccspline
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development FILES_MATCHING PATTERN "*.hpp")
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
