#pragma once
// What one draw asks of the rasterizer besides the mesh and the shader.

#include <cstdint>

#include "brougham/raster/triangle_setup.hpp"

namespace brougham::raster {

struct DrawSettings {
    FaceCull cull = FaceCull::back;
    bool mirrored = false;       // det(world_from_object) < 0: front faces wind the other way
    std::uint32_t object_id = 1; // written per sample (0 means "nothing drawn")
};

} // namespace brougham::raster
