#pragma once
// Euler angles to a quaternion, for people who think in yaw/pitch/roll (and for `brougham quat`).
//
// Convention: the three angles are the rotations about X, Y and Z, in radians, named by axis
// (not by position in the order). The order names the sequence in which they are applied, each
// about the fixed world axes (extrinsic): order XYZ rotates about world X first, then world Y,
// then world Z, so
//     q = q_z * q_y * q_x      (the tutorial's rule: each new rotation multiplies from the left)
// which is the same rotation as intrinsic (object-axis) Z, then Y′, then X″. Blender's "XYZ Euler"
// is this convention; three.js and glm::eulerAngleXYZ use the intrinsic reading of the letters.
//
// Euler angles have gimbal lock (the middle angle at ±90° makes the outer two turn about one
// axis); the quaternion they produce does not, which is the point of converting.

#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "brougham/math/quaternion.hpp"

namespace brougham {

// The six Tait–Bryan sequences, named by the order of application.
enum class EulerOrder { XYZ, XZY, YXZ, YZX, ZXY, ZYX };

// "XYZ", "zyx", ... (case-insensitive); nullopt for anything else.
std::optional<EulerOrder> parse_euler_order(std::string_view text);

std::string to_string(EulerOrder order);

// The rotation by `radians` = (about X, about Y, about Z) applied in `order` about world axes.
// Throws std::invalid_argument for a non-finite angle.
Quaternion quaternion_from_euler(glm::vec3 radians, EulerOrder order);

} // namespace brougham
