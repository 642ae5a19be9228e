# Every dependency comes from a Debian 12 package (see README.md, .ci/install-deps).
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED) # the JSON that --json, --stats and bench print
find_package(TBB REQUIRED)
find_package(ZLIB REQUIRED) # PNG deflate (src/image/png_encoder.cpp)
find_package(hwy REQUIRED)  # Highway: SIMD kernels dispatched at run time (raster/simd_target.hpp)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIOConfig.cmake names /usr/include/opencv4 and fails without OpenCV's
# headers, so OpenImageIO (and stb, which has no CMake config) come through pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
