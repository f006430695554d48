# Install tests: install this build tree into a scratch prefix, then build and run a separate
# consumer project against it, once through find_package(bccspline) and once through
# pkg-config. They need the whole tree built first (cmake --install installs everything).
set(_prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
set(_driver "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh")
set(_consumer "${CMAKE_CURRENT_SOURCE_DIR}/consumer")
# The consumers are built with this build's compiler, tools and generator.
set(_env "CMAKE=${CMAKE_COMMAND}" "CXX=${CMAKE_CXX_COMPILER}" "CMAKE_GENERATOR=${CMAKE_GENERATOR}")

find_program(BASH_EXECUTABLE bash REQUIRED)
find_package(PkgConfig QUIET)

add_test(NAME install.prefix
  COMMAND ${BASH_EXECUTABLE} ${_driver} install ${CMAKE_BINARY_DIR} ${_prefix} $<CONFIG>)
set_tests_properties(install.prefix PROPERTIES
  FIXTURES_SETUP bccspline_installed LABELS install ENVIRONMENT "${_env}")

add_test(NAME install.cmake_consumer
  COMMAND ${BASH_EXECUTABLE} ${_driver} cmake ${_prefix} ${_consumer}
          ${CMAKE_CURRENT_BINARY_DIR}/cmake_consumer ${PROJECT_VERSION} $<CONFIG>)
set_tests_properties(install.cmake_consumer PROPERTIES
  FIXTURES_REQUIRED bccspline_installed LABELS install ENVIRONMENT "${_env}")

# The C++ examples (examples/cpp), built against the installed package and run.
add_test(NAME install.examples
  COMMAND ${BASH_EXECUTABLE} ${_driver} examples ${_prefix} ${PROJECT_SOURCE_DIR}/examples/cpp
          ${CMAKE_CURRENT_BINARY_DIR}/examples $<CONFIG>)
set_tests_properties(install.examples PROPERTIES
  FIXTURES_REQUIRED bccspline_installed LABELS install ENVIRONMENT "${_env}")

if(PKG_CONFIG_FOUND)
  add_test(NAME install.pkgconfig_consumer
    COMMAND ${BASH_EXECUTABLE} ${_driver} pkgconfig ${_prefix} ${CMAKE_INSTALL_LIBDIR} ${_consumer}
            ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig_consumer ${PROJECT_VERSION})
  set_tests_properties(install.pkgconfig_consumer PROPERTIES
    FIXTURES_REQUIRED bccspline_installed LABELS install
    ENVIRONMENT "${_env};PKG_CONFIG=${PKG_CONFIG_EXECUTABLE}")
else()
  message(STATUS "pkg-config not found: install.pkgconfig_consumer is not registered")
endif()
