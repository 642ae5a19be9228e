#pragma once
// How texture coordinates outside [0, 1] are sampled (texture.hpp implements both):
// repeat tiles the texture (u − ⌊u⌋, texel index mod size), clamp holds the edge texels.
// A material chooses one (material.hpp): the scene's `wrap` key, else the MTL's
// `map_Kd -clamp on`, else repeat.

namespace brougham {

enum class WrapMode { repeat, clamp };

} // namespace brougham
