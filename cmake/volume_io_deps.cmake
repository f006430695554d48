# niftilib (with znzlib), teem and zlib for the volume readers and writer.
# Debian's own CMake packages for both are unusable: NIFTIConfig.cmake names files under /usr/lib
# that are installed under /usr/lib/<multiarch>, and TeemConfig.cmake points at the package's
# build directory. So the headers and libraries are looked up directly, and the library links
# them by path (PRIVATE), which also works unchanged for a static libbccspline's export.
find_package(ZLIB REQUIRED)
find_path(BCCSPLINE_NIFTI_INCLUDE_DIR nifti1_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(BCCSPLINE_NIFTIIO_LIBRARY niftiio REQUIRED)
find_library(BCCSPLINE_ZNZ_LIBRARY znz REQUIRED)
find_path(BCCSPLINE_TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
find_library(BCCSPLINE_TEEM_LIBRARY teem REQUIRED)
mark_as_advanced(BCCSPLINE_NIFTI_INCLUDE_DIR BCCSPLINE_NIFTIIO_LIBRARY BCCSPLINE_ZNZ_LIBRARY
                 BCCSPLINE_TEEM_INCLUDE_DIR BCCSPLINE_TEEM_LIBRARY)
set(BCCSPLINE_VOLUME_IO_INCLUDE_DIRS ${BCCSPLINE_NIFTI_INCLUDE_DIR} ${BCCSPLINE_TEEM_INCLUDE_DIR})
set(BCCSPLINE_VOLUME_IO_LIBRARIES ${BCCSPLINE_NIFTIIO_LIBRARY} ${BCCSPLINE_ZNZ_LIBRARY}
    ${BCCSPLINE_TEEM_LIBRARY} ${ZLIB_LIBRARIES} m)
