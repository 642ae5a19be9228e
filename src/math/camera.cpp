#include "brougham/math/camera.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace brougham {

namespace {

// The unit quaternion of a proper rotation matrix (Shepperd's method: divide by the largest
// of the four candidates, so the result stays accurate for every rotation).
Quaternion quaternion_from_rotation(const glm::mat3& m) {
    // m[c][r] is row r, column c.
    const float trace = m[0][0] + m[1][1] + m[2][2];
    Quaternion q;
    if (trace > 0) {
        const float s = std::sqrt(trace + 1.0f) * 2;
        q = {0.25f * s, (m[1][2] - m[2][1]) / s, (m[2][0] - m[0][2]) / s, (m[0][1] - m[1][0]) / s};
    } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
        const float s = std::sqrt(1.0f + m[0][0] - m[1][1] - m[2][2]) * 2;
        q = {(m[1][2] - m[2][1]) / s, 0.25f * s, (m[1][0] + m[0][1]) / s, (m[2][0] + m[0][2]) / s};
    } else if (m[1][1] > m[2][2]) {
        const float s = std::sqrt(1.0f + m[1][1] - m[0][0] - m[2][2]) * 2;
        q = {(m[2][0] - m[0][2]) / s, (m[1][0] + m[0][1]) / s, 0.25f * s, (m[2][1] + m[1][2]) / s};
    } else {
        const float s = std::sqrt(1.0f + m[2][2] - m[0][0] - m[1][1]) * 2;
        q = {(m[0][1] - m[1][0]) / s, (m[2][0] + m[0][2]) / s, (m[2][1] + m[1][2]) / s, 0.25f * s};
    }
    return q.normalized();
}

} // namespace

Camera Camera::look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up) {
    const auto finite = [](glm::vec3 v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    if (!finite(eye) || !finite(target) || !finite(up))
        throw std::invalid_argument("camera position, look_at and up must be finite");
    const glm::vec3 view = target - eye;
    if (glm::length(view) == 0.0f) throw std::invalid_argument("camera position equals look_at");
    const glm::vec3 back = -glm::normalize(view); // camera +Z points away from the target
    const glm::vec3 side = glm::cross(up, back);
    if (!(glm::length(side) > 1e-6f * glm::length(up)))
        throw std::invalid_argument("camera up is parallel to the view direction");
    const glm::vec3 right = glm::normalize(side);
    const glm::vec3 true_up = glm::cross(back, right);
    Camera camera;
    camera.position = eye;
    camera.orientation = quaternion_from_rotation(glm::mat3(right, true_up, back));
    camera.target = target;
    camera.up = up;
    return camera;
}

Camera Camera::from_orientation(glm::vec3 position, Quaternion orientation) {
    Camera camera;
    camera.position = position;
    camera.orientation = orientation.normalized();
    return camera;
}

glm::mat4 Camera::camera_from_world() const {
    if (target) return glm::lookAt(position, *target, up);
    // Inverse of T(position) · R: Rᵀ · T(−position).
    const glm::mat3 world_from_camera = orientation.to_mat3();
    const glm::mat3 rt = glm::transpose(world_from_camera);
    glm::mat4 m(rt);
    m[3] = glm::vec4(-(rt * position), 1.0f);
    return m;
}

glm::mat4 Camera::clip_from_camera(float aspect) const {
    if (projection == Projection::perspective) return glm::perspective(fov_y, aspect, near, far);
    const float half_h = 0.5f * ortho_height;
    const float half_w = half_h * aspect;
    return glm::ortho(-half_w, half_w, -half_h, half_h, near, far);
}

} // namespace brougham
