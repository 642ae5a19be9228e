// brougham_core's side of the OpenImageIO plugin (image/oiio_plugin.hpp): loading the
// module on first use, and the image_io functions that forward to it.

#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "brougham/core/allocation_budget.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/file_ledger.hpp"
#include "image/oiio_plugin.hpp"

namespace brougham {

namespace oiio_plugin {

namespace {

// Where the module may be, in order: beside an installed executable (<prefix>/bin/.. /lib/
// brougham, wherever the prefix was moved), this build tree, the configured install prefix.
std::vector<std::filesystem::path> candidates() {
    std::vector<std::filesystem::path> paths;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) paths.push_back(exe.parent_path().parent_path() / BROUGHAM_OIIO_PLUGIN_LIBDIR);
    paths.emplace_back(BROUGHAM_OIIO_PLUGIN_BUILD_DIR);
    paths.emplace_back(BROUGHAM_OIIO_PLUGIN_INSTALL_DIR);
    for (std::filesystem::path& p : paths) p /= module_name;
    return paths;
}

// Loaded once per process and never unloaded: the table points into the module.
const Functions& load() {
    std::string tried;
    for (const std::filesystem::path& path : candidates()) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
            tried += "\n  " + path.string() + ": not there";
            continue;
        }
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            tried += "\n  " + path.string() + ": " + dlerror();
            continue;
        }
        using Entry = const Functions* (*)();
        const auto entry = reinterpret_cast<Entry>(dlsym(module, entry_point));
        if (!entry) throw Error(path.string() + ": no " + entry_point + " in this module");
        return *entry();
    }
    throw Error(
        std::string("cannot load ") + module_name +
        ", brougham's OpenImageIO plugin (EXR, other image formats, textures, compare):" + tried);
}

} // namespace

// A function static: the first call is thread-safe, and a program that never reads or
// writes through OpenImageIO never loads it.
const Functions& functions() {
    static const Functions& table = load();
    return table;
}

} // namespace oiio_plugin

namespace formats {

WriteSummary write_exr(const Image& image, const std::filesystem::path& path) {
    return oiio_plugin::functions().write_exr(image, path);
}

WriteSummary write_oiio_rgb(const Image& image, const std::filesystem::path& path,
                            RgbStorage storage) {
    return oiio_plugin::functions().write_rgb(image, path, storage);
}

void write_oiio_float_image(const FloatImage& image, const std::filesystem::path& path) {
    oiio_plugin::functions().write_float_image(image, path);
}

ImageMetadata read_oiio_metadata(const std::filesystem::path& path) {
    return oiio_plugin::functions().read_metadata(path);
}

} // namespace formats

FloatImage read_image(const std::filesystem::path& path) {
    return read_image(path, Diagnostics{});
}

FloatImage read_image(const std::filesystem::path& path, const Diagnostics& guards) {
    const RegularFile file = read_input(path, "the image", "an input image", guards);
    const AllocationBudget* budget = guards.budget();
    return oiio_plugin::functions().read_image(file.bytes, path,
                                               budget ? budget->left() : no_size_limit);
}

void load_image_plugin() {
    (void)oiio_plugin::functions();
}

} // namespace brougham
