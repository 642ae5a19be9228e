#pragma once
// The memory a render needs, estimated before anything large is allocated, and the budget it
// must fit (docs/robustness.md). Exceeding the budget is a clear brougham::Error instead of an
// out-of-memory kill half-way through a CI job.
//
// The estimate is an upper bound of the big buffers, not an exact account:
// - framebuffer: what Framebuffer::byte_count says it holds (per sample its colour, depth and
//   object id, per pixel its overdraw count), plus per pixel the resolved image (RGB float
//   colour 12 B, coverage 4 B, depth 4 B) and the 8-bit encoded output (4 B);
// - meshes: each distinct OBJ file counts mesh_bytes_per_file_byte times its size, what
//   tinyobjloader's arrays plus the de-indexed Mesh need for the densest OBJ text
//   (`f 1 1 1` lines: 2.7 bytes per face corner); a file referenced many times counts once,
//   as it is loaded once (MeshCache);
// - shadow maps: each shadowing light keeps its depths (4 B per texel) for the frame, and the
//   largest one's pass needs a 1-sample framebuffer while it is drawn.

#include <cstdint>
#include <filesystem>

#include "brougham/core/allocation_budget.hpp"
#include "brougham/scene/scene.hpp"

namespace brougham {

// 8 GiB: a whole 4× MSAA 4K frame (3840×2160, ~1 GiB) many times over, and below what the
// CI machines and a student laptop have. The commands' default budget is this or the cgroup's
// memory.max, whichever is smaller, and --memory-limit sets another
// (core/allocation_budget.hpp, default_memory_limit).
inline constexpr std::uint64_t memory_budget_bytes = std::uint64_t(8) << 30;

inline constexpr std::uint64_t image_bytes_per_pixel = 12 + 4 + 4 + 4;
inline constexpr std::uint64_t mesh_bytes_per_file_byte = 16;

struct MemoryEstimate {
    std::uint64_t framebuffer = 0; // framebuffer and resolved image
    std::uint64_t meshes = 0;      // every distinct mesh file of the scene
    std::uint64_t shadow_maps = 0; // the shadowing lights' maps and the largest one's pass
    std::uint64_t total() const { return framebuffer + meshes + shadow_maps; }
};

// Framebuffer + resolved image bytes for a width × height image with `samples` per pixel.
std::uint64_t estimate_framebuffer_bytes(int width, int height, int samples);

// The estimate for rendering `scene` at its [image] size (mesh files that cannot be read
// count 0: loading them reports the problem). Mesh files are counted once each, by the key
// MeshCache loads them under (mesh_file_key).
MemoryEstimate estimate_render_memory(const Scene& scene);

// Throws Error("<scene file>: ...") naming both parts of the estimate, the budget and what to
// change when estimate_render_memory(scene) exceeds memory_budget_bytes.
void check_memory_budget(const Scene& scene);

// The same against `budget` (core/allocation_budget.hpp; the command's --memory-limit), which
// the estimate is then charged to, so that what loading reserves later (each texture from its
// header, a large polygon's triangles) comes on top of it.
void check_memory_budget(const Scene& scene, AllocationBudget& budget);

} // namespace brougham
