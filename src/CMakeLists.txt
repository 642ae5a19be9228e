# brougham_core: every part but the command line, from the ground up (docs/design.md). Each part
# is a folder; its sources are every .cpp in it.
set(brougham_parts core math image assets scene raster shading render views frames golden)
set(core_sources "")
foreach(part ${brougham_parts})
  file(GLOB part_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  list(APPEND core_sources ${part_sources})
endforeach()

# Per-file settings name their file; a file that moves must fail the configure, not silently
# lose its setting (set_source_files_properties accepts a path that does not exist).
function(brougham_expect_source file)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
    message(FATAL_ERROR "src/CMakeLists.txt sets properties on ${file}, which does not exist")
  endif()
endfunction()

configure_file(core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/brougham/core/version.hpp @ONLY)

add_library(brougham_core STATIC ${core_sources})
add_library(brougham::brougham_core ALIAS brougham_core)
target_include_directories(brougham_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(brougham_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}) # private headers
target_compile_features(brougham_core PUBLIC cxx_std_20)
# Determinism (docs/design.md §5): no contraction into FMA, here and in consumers that
# instantiate the header-only raster loop with their own shaders. No -ffast-math, no -march=native.
# -fno-math-errno and -fno-trapping-math change no result — sqrt is still the IEEE square root
# and every operation still rounds the same — they only drop errno and floating-point traps
# (which nothing here enables), so a lane loop can vectorize a sqrt. -Wno-psabi: the 8-lane
# FloatLanes (raster/float_lanes.hpp) are AVX-sized vectors, which GCC notes would be passed
# differently by a function compiled for the baseline; every function taking one is inline,
# inlined into the span code compiled for AVX (raster/detail/tier_loops.hpp), so none is.
target_compile_options(brougham_core PUBLIC -ffp-contract=off -fno-math-errno -fno-trapping-math
                                            -Wno-psabi)
target_link_libraries(brougham_core
  PUBLIC glm::glm TBB::tbb
  PRIVATE $<BUILD_INTERFACE:brougham_warnings> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
          PkgConfig::STB ZLIB::ZLIB hwy::hwy ${CMAKE_DL_LIBS})

# The OpenImageIO plugin (src/image/oiio_plugin.hpp): a module loaded on first use, so
# a process that never touches EXR, textures or compare never loads OpenImageIO's ~260
# libraries. It carries its own copies of the few brougham helpers it calls, all hidden.
set(oiio_plugin_dir ${PROJECT_BINARY_DIR}/lib/brougham)
file(GLOB oiio_plugin_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oiio_plugin/*.cpp)
add_library(brougham_oiio MODULE ${oiio_plugin_sources}
            core/diagnostics.cpp core/atomic_file.cpp image/srgb.cpp)
target_include_directories(brougham_oiio PRIVATE
  ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(brougham_oiio PRIVATE cxx_std_20)
target_link_libraries(brougham_oiio PRIVATE brougham_warnings glm::glm PkgConfig::OIIO)
set_target_properties(brougham_oiio PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${oiio_plugin_dir}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(brougham_core brougham_oiio)
# Where the loader looks (src/image/oiio_plugin.hpp has the order): beside an installed
# executable and in the configured install prefix, compile definitions here; and through the
# program's run path, which names this build tree's plugin folder for the programs built here
# (brougham, the tests) and the installed package's for programs built against it
# (cmake/broughamConfig.cmake.in). The installed library carries no build-tree path, so a
# program built against the package never loads a build tree's plugin.
target_link_options(brougham_core INTERFACE $<BUILD_INTERFACE:LINKER:-rpath,${oiio_plugin_dir}>)
brougham_expect_source(image/oiio_plugin_loader.cpp)
set_source_files_properties(image/oiio_plugin_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "BROUGHAM_OIIO_PLUGIN_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}/brougham\";BROUGHAM_OIIO_PLUGIN_INSTALL_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/brougham\"")
# BROUGHAM_VENDORED_PARSERS (the asan and fuzz presets, docs/robustness.md): compile
# tinyobjloader and toml++ from their headers into brougham_core instead of linking Debian's
# uninstrumented shared libraries, so sanitizers and fuzzer coverage reach inside them.
# stb_image_write's implementation is third-party code compiled here: not held to our warnings.
brougham_expect_source(image/png_encoder.cpp)
set_source_files_properties(image/png_encoder.cpp PROPERTIES COMPILE_OPTIONS -w)
# So is stb_image's header parser (image/image_header.cpp).
brougham_expect_source(image/image_header.cpp)
set_source_files_properties(image/image_header.cpp PROPERTIES COMPILE_OPTIONS -w)
# And its PNG decoder for textures (image/png_texture_decoder.cpp).
brougham_expect_source(image/png_texture_decoder.cpp)
set_source_files_properties(image/png_texture_decoder.cpp PROPERTIES COMPILE_OPTIONS -w)
option(BROUGHAM_VENDORED_PARSERS "Compile tinyobjloader and toml++ from their headers" OFF)
if(BROUGHAM_VENDORED_PARSERS)
  # assets/tinyobjloader_implementation.cpp holds the implementation under this definition.
  target_compile_definitions(brougham_core PRIVATE BROUGHAM_VENDORED_PARSERS=1 TOML_HEADER_ONLY=1)
  get_target_property(vendored_includes tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(brougham_core SYSTEM PRIVATE ${vendored_includes})
else()
  target_link_libraries(brougham_core PRIVATE tinyobjloader::tinyobjloader
                                              tomlplusplus::tomlplusplus)
endif()

install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/brougham/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brougham/core)

# The command line as a library (include/brougham/cli/run.hpp): argument parsing and messages
# only. CLI11 and nlohmann-json are header-only and private, so a program linking brougham_cli
# needs neither installed.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(brougham_cli STATIC ${cli_sources})
add_library(brougham::brougham_cli ALIAS brougham_cli)
target_link_libraries(brougham_cli
  PUBLIC brougham_core
  PRIVATE $<BUILD_INTERFACE:brougham_warnings> $<BUILD_INTERFACE:CLI11::CLI11>
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_include_directories(brougham_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The executable: the command line with the built-in shaders.
add_executable(brougham main.cpp huge_page_allocation.cpp)
target_link_libraries(brougham PRIVATE brougham_cli brougham_warnings)
set_target_properties(brougham PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
