#pragma once
// The OpenImageIO plugin: everything brougham reads or writes through OpenImageIO lives in a
// separate module, libbrougham_oiio.so, loaded the first time it is needed.
//
// Why: linking OpenImageIO brings its whole dependency tree (a few hundred shared libraries)
// into every process, and the dynamic loader relocates all of it before main runs, which costs
// more than a whole small render (bench/RESULTS.md, "Figures moved out of the code"). A PNG
// render whose textures are all PNG (decoded in brougham_core, png_texture_decoder.hpp) never
// needs OpenImageIO, so it does not pay for it.
//
// Where the module is looked for, in this order (oiio_plugin_loader.cpp; the install paths are
// compile definitions set in src/CMakeLists.txt):
//   1. $BROUGHAM_PLUGIN_DIR when it is set and not empty — there and nowhere else, so it
//      overrides every place below;
//   2. <exe dir>/../<libdir>/brougham — beside an installed executable (brougham itself),
//      wherever the install prefix has been moved since;
//   3. the program's run path (dlopen of the bare name, so LD_LIBRARY_PATH too): a program built
//      in brougham's build tree (brougham, the tests) has the build tree's lib/brougham there
//      (src/CMakeLists.txt), and a program built against an installed brougham package has
//      that package's <libdir>/brougham (cmake/broughamConfig.cmake.in), so it loads the plugin
//      of the brougham it was built against wherever that is installed — never a build tree's,
//      whose path the installed library does not hold;
//   4. the configured install prefix's <libdir>/brougham.
// The first one that exists and loads is used; when none does, the first call throws Error
// naming the module and, for each place, why it was not used. image_plugin_path()
// (image_io.hpp) says which one a process loaded. Both sides are built from this
// tree by the same compiler, so the table below may pass C++ types and exceptions
// (brougham::Error) across.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "brougham/core/diagnostics.hpp"
#include "brougham/image/image_io.hpp"
#include "image/image_file_formats.hpp"

namespace brougham::oiio_plugin {

inline constexpr const char* module_name = "libbrougham_oiio.so";
inline constexpr const char* entry_point = "brougham_oiio_plugin_v1";

// A texture file's pixels as stored: 8-bit codes, or floats for every other type.
struct TexturePixels {
    int width = 0, height = 0, channels = 0;
    bool is_8bit = false, is_float = false;
    std::vector<std::uint8_t> codes; // is_8bit
    std::vector<float> values;       // otherwise
};

// What loading a width × height texture of `channels` channels holds at once: the decoded file
// (at most a float per channel), level 0's RGBA floats and the mip chain below it (a third
// more), with a little per level (assets/texture.hpp).
inline std::uint64_t texture_memory_bytes(int width, int height, int channels) {
    const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
    return pixels * std::uint64_t(channels) * 4 + pixels * 16 * 4 / 3 + 64 * 64;
}

// Throws Error(where, …) when loading the texture (texture_memory_bytes, plus its file's
// `file_bytes`) needs more than the `max_bytes` left of the memory budget.
inline void check_texture_budget(const FileLoc& where, int width, int height, int channels,
                                 std::size_t file_bytes, std::uint64_t max_bytes) {
    const std::uint64_t needed = texture_memory_bytes(width, height, channels) + file_bytes;
    if (needed > max_bytes)
        throw Error(where, "the texture (" + std::to_string(width) + "x" + std::to_string(height) +
                               ") needs about " + std::to_string(needed >> 20) +
                               " MiB, more than the " + std::to_string(max_bytes >> 20) +
                               " MiB left of brougham's memory budget (--memory-limit)");
}

// OIIO's ImageBufAlgo::compare over two w×h×channels float buffers.
struct CompareStats {
    double mean_error = 0, rms_error = 0, psnr = 0, max_error = 0;
    int max_x = 0, max_y = 0, max_channel = 0;
    std::size_t failing = 0, warning = 0; // above fail; above warn (failing ones included)
};

struct Functions {
    WriteSummary (*write_exr)(const Image&, const std::filesystem::path&);
    WriteSummary (*write_rgb)(const Image&, const std::filesystem::path&, formats::RgbStorage);
    void (*write_float_image)(const FloatImage&, const std::filesystem::path&);
    // Decodes `bytes`, the content of the file `path` names (read and checked by brougham_core,
    // core/regular_file.hpp), through an in-memory IOProxy; OpenImageIO never opens the path.
    // The decoded pixels may take at most `max_bytes`: the header is checked before anything is
    // allocated. What the libraries print to stderr while decoding is part of the message.
    FloatImage (*read_image)(const std::string& bytes, const std::filesystem::path& path,
                             std::uint64_t max_bytes);
    // The same for a texture. Throws Error("<path>: cannot read texture: …").
    TexturePixels (*read_texture_pixels)(const std::string& bytes,
                                         const std::filesystem::path& path,
                                         std::uint64_t max_bytes);
    CompareStats (*compare)(const float* a, const float* b, int width, int height, int channels,
                            float fail, float warn);
    // OIIO's ImageBufAlgo::color_map of w×h values in [0, 1] into rgb (3 floats per pixel);
    // false with the reason in `error` when the map is unknown.
    bool (*color_map)(const float* values, int width, int height, const std::string& map,
                      float* rgb, std::string& error);
    // The file's string attributes (image_file_formats.hpp, read_oiio_metadata).
    ImageMetadata (*read_metadata)(const std::filesystem::path&);
};

// In brougham_core: the module's functions, loading it on the first call (later calls reuse
// it; safe from any thread). Throws Error naming the module and the loader's reason.
const Functions& functions();
// The file the module was loaded from (loading it as functions() does).
const std::filesystem::path& loaded_path();

// In the module (src/oiio_plugin/oiio_texture_pixels.cpp, oiio_image_algorithms.cpp).
TexturePixels read_texture_pixels(const std::string& bytes, const std::filesystem::path& path,
                                  std::uint64_t max_bytes);
FloatImage read_image_bytes(const std::string& bytes, const std::filesystem::path& path,
                            std::uint64_t max_bytes);
CompareStats compare(const float* a, const float* b, int width, int height, int channels,
                     float fail, float warn);
bool color_map(const float* values, int width, int height, const std::string& map, float* rgb,
               std::string& error);

} // namespace brougham::oiio_plugin
