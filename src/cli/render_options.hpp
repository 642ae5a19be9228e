#pragma once
// The options render, bench and check share, declared once so they read and check the same.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "brougham/core/allocation_budget.hpp"
#include "brougham/image/image.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/animation.hpp"
#include "brougham/scene/scene.hpp"
#include "brougham/scene/scene_assets.hpp"
#include "cli/option_checks.hpp"
#include "cli/usage_error.hpp"

namespace brougham::cli {

inline void add_threads_option(CLI::App* sub, int& threads) {
    sub->add_option("--threads", threads,
                    "Rasterizer threads, 1 to 1024 (default: BROUGHAM_THREADS, else the CPUs "
                    "this process may use, within its cgroup's CPU quota)")
        ->type_name("N")
        ->check(integer_from(1, 1024));
}

// The threads to ask for: --threads when given, else BROUGHAM_THREADS when set (an integer from
// 1 to 1024; anything else is a usage error naming the variable), else 0, which the library
// reads as default_thread_count() (the CPUs this process may use, within its cgroup's quota).
inline int threads_to_use(int option) {
    if (option > 0) return option;
    const char* text = std::getenv("BROUGHAM_THREADS");
    if (!text || !*text) return 0;
    const std::string value = text;
    int threads = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), threads);
    if (ec != std::errc() || end != value.data() + value.size() || threads < 1 || threads > 1024)
        throw UsageError("BROUGHAM_THREADS=" + value + ": must be an integer from 1 to 1024");
    return threads;
}

inline void add_size_options(CLI::App* sub, int& width, int& height) {
    const std::string range = " (1 to " + std::to_string(max_image_side) + ")";
    sub->add_option("--width", width, "Override [image] width" + range)
        ->type_name("PIXELS")
        ->check(integer_from(1, max_image_side));
    sub->add_option("--height", height, "Override [image] height" + range)
        ->type_name("PIXELS")
        ->check(integer_from(1, max_image_side));
}

inline void add_rasterizer_option(CLI::App* sub, RasterizerKind& rasterizer) {
    add_choice_option(sub, "--rasterizer", rasterizer,
                      {{"tiled", RasterizerKind::tiled}, {"reference", RasterizerKind::reference}},
                      "rasterizer", "tiled (default, parallel) or reference (the scalar oracle)");
}

// --memory-limit SIZE (2G, 512M, 1.5GiB, bytes): the memory budget of the command
// (core/allocation_budget.hpp); 0 keeps the default, the smaller of 8 GiB and the cgroup's.
inline void add_memory_limit_option(CLI::App* sub, std::uint64_t& limit) {
    sub->add_option_function<std::string>(
           "--memory-limit",
           [&limit](const std::string& text) {
               const auto bytes = parse_memory_size(text);
               if (!bytes)
                   throw CLI::ValidationError("--memory-limit",
                                              "'" + text + "' is not a size (e.g. 2G, 512M)");
               limit = *bytes;
           },
           "Memory budget for what the input asks for (default: the smaller of 8G and the "
           "cgroup's memory.max)")
        ->type_name("SIZE");
}

inline void add_set_option(CLI::App* sub, std::vector<std::string>& overrides) {
    sub->add_option("--set", overrides,
                    "Override a scene value: key.path=value (TOML value), e.g. camera.fov_y=30")
        ->type_name("KEY=VALUE");
}

// What -v says was loaded.
inline std::string loaded_text(const Scene& scene, const SceneAssets& assets) {
    std::vector<const Mesh*> meshes;
    std::size_t triangles = 0;
    for (const ObjectAssets& object : assets.objects)
        if (std::find(meshes.begin(), meshes.end(), object.mesh.get()) == meshes.end()) {
            meshes.push_back(object.mesh.get());
            triangles += object.mesh->indices.size() / 3;
        }
    return "loaded " + scene.file.string() + ": " + std::to_string(scene.objects.size()) +
           " object(s), " + std::to_string(meshes.size()) + " mesh(es) with " +
           std::to_string(triangles) + " triangles, " + std::to_string(scene.lights.size()) +
           " light(s), " + std::to_string(scene.image.width) + "x" +
           std::to_string(scene.image.height) + " at " + std::to_string(scene.image.samples) +
           " sample(s) per pixel, " + std::to_string(frame_count(scene)) + " frame(s)";
}

} // namespace brougham::cli
