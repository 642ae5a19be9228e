#pragma once
// Quaternions for orientation: q = w + xi + yj + zk, with i² = j² = k² = ijk = −1.
//
// A unit quaternion (w, x, y, z) = (cos θ/2, axis · sin θ/2) rotates by θ radians about
// `axis`, counter-clockwise when the axis points at the viewer (right-handed). q and −q are
// the same rotation; w is cos(θ/2), not "the amount of rotation".
//
// Composition: `total = local * total` applies `local` *after* `total`, about the world axes
// (the tutorial's rule); `total * local` applies `local` first, about the object's own axes.
// The product is not commutative.
//
// Layout is the tutorial's (w, x, y, z). GLM's glm::quat stores (x, y, z, w): mind the order.
// "The tutorial" is "Using Quaternion to Perform 3D rotations" (cprogramming.com); its formulas
// and errata are in docs/quaternions.md.

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace brougham {

struct Quaternion {
    float w = 1, x = 0, y = 0, z = 0;

    static constexpr Quaternion identity() { return {1, 0, 0, 0}; }

    // Rotation of `radians` about `axis` (any non-zero length; it is normalized here).
    // Throws std::invalid_argument for a zero or non-finite axis, or a non-finite angle.
    static Quaternion from_axis_angle(glm::vec3 axis, float radians);

    // w² + x² + y² + z²; 1 for a rotation.
    float norm2() const { return w * w + x * x + y * y + z * z; }

    // (w, −x, −y, −z): the inverse rotation of a unit quaternion.
    Quaternion conjugate() const { return {w, -x, -y, -z}; }

    // conjugate / norm2: undefined (non-finite) for the zero quaternion.
    Quaternion inverse() const;

    // This quaternion scaled to unit length. Undefined (non-finite) for the zero quaternion.
    Quaternion normalized() const;

    // Renormalizes only when |norm2() − 1| > tolerance, so no square root is taken while the
    // quaternion is within tolerance (the tutorial's trick). Returns whether it renormalized;
    // afterwards |norm2() − 1| ≤ 1e-6. Floating-point products of unit quaternions drift, so a
    // `total` updated every frame needs this.
    bool renormalize_if_needed(float tolerance);

    // Rotates v by this (unit) quaternion: q v q*, the same as to_mat3() * v up to rounding.
    glm::vec3 rotate(glm::vec3 v) const;

    // The rotation matrix of a unit quaternion (column vectors, p' = M p). Row 2, column 3 is
    // 2yz − 2wx and row 3, column 2 is 2yz + 2wx: the tutorial prints these two swapped.
    glm::mat3 to_mat3() const;
    glm::mat4 to_mat4() const;

    // The rotation angle in [0, π] and a unit axis; the axis is +x for the identity.
    float angle() const;
    glm::vec3 axis() const;

    friend bool operator==(const Quaternion&, const Quaternion&) = default;
};

// Hamilton product: (a * b) rotates by b first, then by a.
Quaternion operator*(const Quaternion& a, const Quaternion& b);

// 4D dot product; |dot| near 1 means nearly the same rotation.
float dot(const Quaternion& a, const Quaternion& b);

// Spherical linear interpolation between unit quaternions along the shortest arc (uses −b when
// a·b < 0), falling back to normalized lerp when the angle is tiny. t = 0 gives a, t = 1 gives
// b (or −b). The result is unit length.
Quaternion slerp(const Quaternion& a, const Quaternion& b, float t);

} // namespace brougham
