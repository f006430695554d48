add_executable(bccspline_cli
  main.cpp
  usage.cpp
  arguments.cpp
  shared_options.cpp
  progress.cpp
  command_devices.cpp
  command_calibrate.cpp
  command_filters.cpp
  command_kernel.cpp
  command_info.cpp
  command_convert.cpp
  command_downsample.cpp
  volume_options.cpp
  command_error.cpp
  command_reconstruct.cpp
  command_spectrum.cpp
  command_render.cpp
  command_figures.cpp
  command_version.cpp
  camera_options.cpp
  image_outputs.cpp
)
set_target_properties(bccspline_cli PROPERTIES OUTPUT_NAME bccspline)
target_link_libraries(bccspline_cli PRIVATE bccspline::bccspline bccspline::study)
target_compile_options(bccspline_cli PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS bccspline_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
