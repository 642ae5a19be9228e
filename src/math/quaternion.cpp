#include "brougham/math/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace brougham {

Quaternion Quaternion::from_axis_angle(glm::vec3 axis, float radians) {
    if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z))
        throw std::invalid_argument("rotation axis must be finite");
    // Divide by the largest component first: |axis|² of a finite, non-zero axis can under- or
    // overflow a float (1e-30 or 1e30), and the contract accepts any non-zero length.
    const float largest = std::max({std::fabs(axis.x), std::fabs(axis.y), std::fabs(axis.z)});
    if (largest == 0.0f) throw std::invalid_argument("rotation axis must be non-zero");
    if (!std::isfinite(radians)) throw std::invalid_argument("rotation angle must be finite");
    const glm::vec3 unit = glm::normalize(axis / largest);
    const float half = 0.5f * radians;
    const float s = std::sin(half);
    return {std::cos(half), unit.x * s, unit.y * s, unit.z * s};
}

Quaternion Quaternion::inverse() const {
    const float n = norm2();
    return {w / n, -x / n, -y / n, -z / n};
}

Quaternion Quaternion::normalized() const {
    const float n = std::sqrt(norm2());
    return {w / n, x / n, y / n, z / n};
}

bool Quaternion::renormalize_if_needed(float tolerance) {
    if (std::fabs(norm2() - 1.0f) <= tolerance) return false;
    *this = normalized();
    return true;
}

// The tutorial's product formulas, which are right.
Quaternion operator*(const Quaternion& a, const Quaternion& b) {
    return {
        a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
        a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
        a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
        a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
    };
}

float dot(const Quaternion& a, const Quaternion& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

glm::vec3 Quaternion::rotate(glm::vec3 v) const {
    // v' = v + 2w (u × v) + 2 u × (u × v), with u = (x, y, z): q v q* expanded.
    const glm::vec3 u{x, y, z};
    const glm::vec3 t = 2.0f * glm::cross(u, v);
    return v + w * t + glm::cross(u, t);
}

glm::mat3 Quaternion::to_mat3() const {
    // Written row by row as in the tutorial, stored column-major as GLM wants (m[col][row]).
    // The unit-quaternion form 1 − 2(..) is used, so callers pass unit quaternions.
    const float xx = x * x, yy = y * y, zz = z * z;
    const float xy = x * y, xz = x * z, yz = y * z;
    const float wx = w * x, wy = w * y, wz = w * z;
    glm::mat3 m;
    m[0][0] = 1 - 2 * (yy + zz);
    m[1][0] = 2 * (xy - wz);
    m[2][0] = 2 * (xz + wy);
    m[0][1] = 2 * (xy + wz);
    m[1][1] = 1 - 2 * (xx + zz);
    m[2][1] = 2 * (yz - wx); // row 2, column 3: the tutorial prints 2yz + 2wx
    m[0][2] = 2 * (xz - wy);
    m[1][2] = 2 * (yz + wx); // row 3, column 2: the tutorial prints 2yz − 2wx
    m[2][2] = 1 - 2 * (xx + yy);
    return m;
}

glm::mat4 Quaternion::to_mat4() const {
    return glm::mat4(to_mat3());
}

float Quaternion::angle() const {
    const Quaternion u = normalized();
    const float s = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
    // atan2 is accurate near 0 and π, where acos(w) is not; |w| folds q and −q together.
    return 2.0f * std::atan2(s, std::fabs(u.w));
}

glm::vec3 Quaternion::axis() const {
    const glm::vec3 v{x, y, z};
    const float s = glm::length(v);
    if (s == 0.0f) return {1, 0, 0};
    return (w < 0 ? -v : v) / s;
}

Quaternion slerp(const Quaternion& a, const Quaternion& b_in, float t) {
    Quaternion b = b_in;
    float cos_theta = dot(a, b);
    if (cos_theta < 0) { // shortest arc: q and −q are the same rotation
        b = {-b.w, -b.x, -b.y, -b.z};
        cos_theta = -cos_theta;
    }
    float wa, wb;
    if (cos_theta > 0.9995f) { // tiny angle: sin θ ≈ 0, so lerp and normalize
        wa = 1 - t;
        wb = t;
    } else {
        const float theta = std::acos(cos_theta);
        const float sin_theta = std::sin(theta);
        wa = std::sin((1 - t) * theta) / sin_theta;
        wb = std::sin(t * theta) / sin_theta;
    }
    const Quaternion r{wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y,
                       wa * a.z + wb * b.z};
    return r.normalized();
}

} // namespace brougham
