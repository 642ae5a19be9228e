// brougham_core's side of the OpenImageIO plugin (image/oiio_plugin.hpp): loading the
// module on first use, and the image_io functions that forward to it.

#include <dlfcn.h>

#include <cstdlib>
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

struct Module {
    const Functions* table;
    std::filesystem::path path;
};

// A place to look: a file, or the bare name for the dynamic loader's own search (the
// program's run path, LD_LIBRARY_PATH, the system's folders), with how messages name it.
struct Candidate {
    std::filesystem::path file;
    std::string described;
};

// Where the module may be, in the order oiio_plugin.hpp gives.
std::vector<Candidate> candidates() {
    std::vector<Candidate> places;
    const auto at = [&](const std::filesystem::path& folder, std::string why) {
        places.push_back(
            {folder / module_name, (folder / module_name).string() + " (" + why + ")"});
    };
    if (const char* dir = std::getenv("BROUGHAM_PLUGIN_DIR"); dir && *dir) {
        at(dir, "BROUGHAM_PLUGIN_DIR");
        return places;
    }
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec)
        at(exe.parent_path().parent_path() / BROUGHAM_OIIO_PLUGIN_LIBDIR, "beside the executable");
    places.push_back({module_name, std::string(module_name) + " (the program's run path)"});
    at(BROUGHAM_OIIO_PLUGIN_INSTALL_DIR, "the configured install prefix");
    return places;
}

// The file a loaded module came from: its entry point's object, as the dynamic loader knows it.
std::filesystem::path file_of(void* entry, const std::filesystem::path& fallback) {
    Dl_info info{};
    if (dladdr(entry, &info) && info.dli_fname && *info.dli_fname) return info.dli_fname;
    return fallback;
}

// Loaded once per process and never unloaded: the table points into the module.
Module load() {
    std::string tried;
    for (const Candidate& place : candidates()) {
        std::error_code ec;
        const bool bare = !place.file.has_parent_path();
        if (!bare && !std::filesystem::exists(place.file, ec)) {
            tried += "\n  " + place.described + ": not there";
            continue;
        }
        void* module = dlopen(place.file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            tried += "\n  " + place.described + ": " + dlerror();
            continue;
        }
        using Entry = const Functions* (*)();
        void* symbol = dlsym(module, entry_point);
        if (!symbol) throw Error(place.described + ": no " + entry_point + " in this module");
        const auto entry = reinterpret_cast<Entry>(symbol);
        return {entry(), file_of(symbol, place.file)};
    }
    throw Error(
        std::string("cannot load ") + module_name +
        ", brougham's OpenImageIO plugin (EXR, other image formats, textures, compare):" + tried);
}

// A function static: the first call is thread-safe, and a program that never reads or
// writes through OpenImageIO never loads it.
const Module& module() {
    static const Module loaded = load();
    return loaded;
}

} // namespace

const Functions& functions() {
    return *module().table;
}

const std::filesystem::path& loaded_path() {
    return module().path;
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

std::filesystem::path image_plugin_path() {
    return oiio_plugin::loaded_path();
}

void load_image_plugin() {
    (void)oiio_plugin::functions();
}

} // namespace brougham
