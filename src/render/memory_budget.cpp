#include "brougham/render/memory_budget.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>

#include "brougham/assets/mesh_cache.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/raster/framebuffer.hpp"

namespace brougham {

namespace {

std::string gib(std::uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f GiB", double(bytes) / double(std::uint64_t(1) << 30));
    return text;
}

} // namespace

std::uint64_t estimate_framebuffer_bytes(int width, int height, int samples) {
    const std::uint64_t pixels =
        std::uint64_t(width > 0 ? width : 0) * std::uint64_t(height > 0 ? height : 0);
    return Framebuffer::byte_count(width, height, samples) + pixels * image_bytes_per_pixel;
}

MemoryEstimate estimate_render_memory(const Scene& scene) {
    MemoryEstimate estimate;
    estimate.framebuffer =
        estimate_framebuffer_bytes(scene.image.width, scene.image.height, scene.image.samples);
    // Count each file once, as MeshCache loads it once.
    std::set<std::filesystem::path> files;
    for (const SceneObject& object : scene.objects) {
        if (!files.insert(mesh_file_key(object.mesh)).second) continue;
        std::error_code ec;
        const std::uintmax_t size = std::filesystem::file_size(object.mesh, ec);
        if (!ec) estimate.meshes += std::uint64_t(size) * mesh_bytes_per_file_byte;
    }
    std::uint64_t largest_pass = 0;
    for (const Light& light : scene.lights) {
        if (!light.shadows) continue;
        const std::uint64_t texels =
            std::uint64_t(light.shadow_map_size) * std::uint64_t(light.shadow_map_size);
        estimate.shadow_maps += texels * sizeof(float);
        largest_pass = std::max(
            largest_pass, Framebuffer::byte_count(light.shadow_map_size, light.shadow_map_size, 1));
    }
    estimate.shadow_maps += largest_pass;
    return estimate;
}

void check_memory_budget(const Scene& scene) {
    AllocationBudget budget(memory_budget_bytes);
    check_memory_budget(scene, budget);
}

void check_memory_budget(const Scene& scene, AllocationBudget& budget) {
    const MemoryEstimate estimate = estimate_render_memory(scene);
    if (estimate.total() <= budget.left()) {
        budget.reserve(estimate.total(), FileLoc{scene.file.string()}, "the render");
        return;
    }
    throw Error(FileLoc{scene.file.string()},
                "the render needs about " + gib(estimate.total()) + " (framebuffer " +
                    std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) +
                    " at " + std::to_string(scene.image.samples) + " sample(s): " +
                    gib(estimate.framebuffer) + ", meshes: " + gib(estimate.meshes) +
                    (estimate.shadow_maps ? ", shadow maps: " + gib(estimate.shadow_maps) : "") +
                    "), more than brougham's " + gib(budget.limit()) +
                    " budget; lower [image] width/height or samples, or use smaller meshes");
}

} // namespace brougham
