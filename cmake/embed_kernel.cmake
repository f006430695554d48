# Turns one OpenCL C source into a C++ translation unit holding it as a KernelSource
# (cmake/kernel_sources.cmake), so the library never reads kernels from disk at run time.
# Run as: cmake -DIN=.. -DOUT=.. -DNAME=.. -DFILE_NAME=.. -DNAMESPACE=.. -DHEADER=.. -P this
file(READ "${IN}" content)
# A raw string literal cannot hold its own delimiter; the kernels never contain it.
string(FIND "${content}" ")clsrc\"" bad)
if(NOT bad EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter")
endif()
file(WRITE "${OUT}.tmp"
  "// Generated from ${IN} at build time; do not edit.\n"
  "#include \"${HEADER}\"\n"
  "namespace ${NAMESPACE} {\n"
  "const ::bccspline::KernelSource ${NAME} = {\"${FILE_NAME}\", R\"clsrc(${content})clsrc\"};\n"
  "}\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
