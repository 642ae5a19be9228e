// See fuzz_harnesses.hpp for the input layouts and the contract.

#include "fuzz/fuzz_harnesses.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "brougham/assets/mesh_bounds.hpp"
#include "brougham/assets/mesh_loader.hpp"
#include "brougham/assets/mesh_normals.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/golden/image_compare.hpp"
#include "brougham/image/image_io.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_parser.hpp"
#include "image/png_texture_decoder.hpp"

namespace brougham::fuzz {

namespace {

// A private folder for the files a harness must write, made once per process.
const std::filesystem::path& scratch_folder() {
    static const std::filesystem::path folder = [] {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "brougham-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) std::abort();
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(scratch_folder(), ignored);
        });
        return std::filesystem::path(pattern);
    }();
    return folder;
}

void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// A valid scene for the overrides target: every section the overrides can reach.
constexpr std::string_view base_scene = R"(
[image]
width = 64
height = 36
samples = 1
[camera]
position = [0.0, 0.4, 3.0]
look_at = [0.0, 0.3, 0.0]
[[light]]
type = "directional"
direction = [-0.5, -1.0, -0.3]
[[object]]
mesh = "meshes/cube.obj"
orientation = { axis = [0.0, 1.0, 0.0], angle = 30.0 }
material = { shading = "lambert", color = [0.8, 0.8, 0.8] }
)";

} // namespace

std::pair<std::string_view, std::string_view> split_at_marker(std::string_view text,
                                                              std::string_view marker) {
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        if (text.substr(start, end - start) == marker)
            return {text.substr(0, start), end < text.size() ? text.substr(end + 1) : ""};
        start = end + 1;
    }
    return {text, ""};
}

std::vector<std::string> lines_of(std::string_view text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        lines.emplace_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

void run_scene_input(const std::uint8_t* data, std::size_t size) {
    const auto [toml, overrides_text] = split_at_marker(as_text(data, size), "%%SET%%");
    const std::vector<std::string> overrides = lines_of(overrides_text);
    Diagnostics diagnostics;
    try {
        parse_scene_text(toml, "fuzz.toml", diagnostics, overrides);
    } catch (const Error&) {
    }
}

void run_overrides_input(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::string> overrides = lines_of(as_text(data, size));
    Diagnostics diagnostics;
    try {
        parse_scene_text(base_scene, "fuzz.toml", diagnostics, overrides);
    } catch (const Error&) {
    }
}

void run_obj_input(const std::uint8_t* data, std::size_t size) {
    const auto [obj, mtl] = split_at_marker(as_text(data, size), "%%MTL%%");
    const std::filesystem::path obj_path = scratch_folder() / "fuzz.obj";
    write_bytes(obj_path, obj);
    write_bytes(scratch_folder() / "fuzz.mtl", mtl);
    Diagnostics diagnostics;
    try {
        const Mesh mesh = load_obj(obj_path, diagnostics);
        // What render does next with a loaded mesh: bounds for `fit`, derived normals.
        (void)mesh_bounds(mesh);
        (void)fit_matrix(mesh);
        (void)with_normals(mesh, NormalsMode::smooth);
    } catch (const Error&) {
    }
}

void run_image_compare_input(const std::uint8_t* data, std::size_t size) {
    if (size < 3) return;
    static constexpr const char* extensions[] = {".png", ".ppm", ".tga", ".bmp", ".hdr", ".exr"};
    const char* extension = extensions[data[0] % std::size(extensions)];
    const std::string_view rest = as_text(data + 3, size - 3);
    const std::size_t first_size =
        rest.empty() ? 0 : (std::size_t(data[1]) | std::size_t(data[2]) << 8) % (rest.size() + 1);
    const std::filesystem::path a = scratch_folder() / (std::string("new") + extension);
    const std::filesystem::path b = scratch_folder() / (std::string("ref") + extension);
    write_bytes(a, rest.substr(0, first_size));
    write_bytes(b, rest.substr(first_size));
    try {
        const CompareResult result = compare_files(a, b);
        // A file error must say why (the message `compare` prints).
        if (result.verdict == Verdict::file_error && result.reason.empty()) std::abort();
        (void)to_json(result, CompareThresholds{});
    } catch (const Error&) {
    }
}

void run_png_texture_input(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(as_text(data, size));
    try {
        const auto pixels = decode_png_texture(bytes, "fuzz.png", std::uint64_t(64) << 20);
        // What it decodes is whole: as many values as its size says.
        if (pixels) {
            const std::size_t values = std::size_t(pixels->width) * std::size_t(pixels->height) *
                                       std::size_t(pixels->channels);
            if ((pixels->is_8bit ? pixels->codes.size() : pixels->values.size()) != values)
                std::abort();
        }
    } catch (const Error&) {
    }
}

} // namespace brougham::fuzz
