#pragma once
// The options render, bench and check share, declared once so they read and check the same.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "brougham/core/allocation_budget.hpp"
#include "brougham/image/image.hpp"
#include "brougham/render/scene_renderer.hpp"
#include "brougham/scene/scene.hpp"

namespace brougham::cli {

inline void add_threads_option(CLI::App* sub, int& threads) {
    sub->add_option("--threads", threads, "Rasterizer threads (default: all cores)")
        ->check(CLI::Range(1, 1024));
}

inline void add_size_options(CLI::App* sub, int& width, int& height) {
    sub->add_option("--width", width, "Override [image] width")
        ->check(CLI::Range(1, max_image_side));
    sub->add_option("--height", height, "Override [image] height")
        ->check(CLI::Range(1, max_image_side));
}

inline void add_rasterizer_option(CLI::App* sub, RasterizerKind& rasterizer) {
    const std::map<std::string, RasterizerKind> rasterizers{
        {"tiled", RasterizerKind::tiled}, {"reference", RasterizerKind::reference}};
    sub->add_option("--rasterizer", rasterizer,
                    "tiled (default, parallel) or reference (the scalar oracle)")
        ->transform(CLI::CheckedTransformer(rasterizers, CLI::ignore_case));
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
                    "Override a scene value: key.path=value (TOML value), e.g. camera.fov_y=30");
}

} // namespace brougham::cli
