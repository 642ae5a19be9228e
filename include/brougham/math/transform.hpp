#pragma once
// An object's placement in the world: world_from_object = T(position) · R(orientation) · S(scale).

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "brougham/math/quaternion.hpp"

namespace brougham {

struct Transform {
    glm::vec3 position{0, 0, 0};
    Quaternion orientation = Quaternion::identity(); // unit length
    glm::vec3 scale{1, 1, 1};                        // no component zero

    // T · R · S, mapping object-space points to world space (column vectors).
    glm::mat4 world_from_object() const;
    // T · rotation · S: the same product with a rotation matrix made elsewhere (a course
    // exercise's own quaternion-to-matrix function); world_from_object() is this with
    // orientation.to_mat3().
    glm::mat4 world_from_object_with(const glm::mat3& rotation) const;

    // Inverse transpose of the upper 3×3 of world_from_object(): maps object normals to world
    // normals that stay perpendicular to surfaces under non-uniform scale (not unit length).
    glm::mat3 normal_matrix() const;

    // True when the transform mirrors (det < 0): the winding of front faces flips.
    bool mirrors() const { return scale.x * scale.y * scale.z < 0; }
};

// Inverse transpose of the upper 3×3 of any affine matrix.
glm::mat3 normal_matrix_of(const glm::mat4& world_from_object);

} // namespace brougham
