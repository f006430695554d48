# The Python extension bccspline._core (pybind11) over bccspline::bccspline and bccspline::study.
# Built by `pip install .` (pyproject.toml), which configures with BUILD_SHARED_LIBS=OFF so that
# both libraries are linked into the extension itself: the installed package needs no
# libbccspline on the loader's path.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.12 CONFIG REQUIRED)

pybind11_add_module(bccspline_python MODULE
  src/module.cpp
  src/errors.cpp
  src/bind_devices.cpp
  src/bind_filters.cpp
  src/bind_volume.cpp
  src/bind_reconstruct.cpp
  src/bind_render.cpp
  src/bind_study.cpp)
set_target_properties(bccspline_python PROPERTIES OUTPUT_NAME _core)
target_link_libraries(bccspline_python PRIVATE bccspline::study bccspline::bccspline)
target_compile_options(bccspline_python PRIVATE -Wall -Wextra)
# Without OpenImageIO (pyproject.toml sets BCCSPLINE_WITH_IMAGE_IO=OFF) the package reads and
# writes PNG and EXR in Python (bccspline/_image_files.py); _core.image_files says which.
target_compile_definitions(bccspline_python PRIVATE BCCSPLINE_WITH_IMAGE_IO=$<BOOL:${BCCSPLINE_WITH_IMAGE_IO}>)

# The package's only installed file besides the pure-Python ones that scikit-build-core copies.
install(TARGETS bccspline_python LIBRARY DESTINATION bccspline COMPONENT python)
