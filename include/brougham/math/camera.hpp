#pragma once
// A pinhole or orthographic camera. The camera looks down its own −Z with +Y up (OpenGL/glTF);
// clip space is OpenGL's (z in [−w, w]).

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "brougham/math/quaternion.hpp"

namespace brougham {

enum class Projection { perspective, orthographic };

struct Camera {
    glm::vec3 position{0, 0, 0};
    Quaternion orientation = Quaternion::identity(); // world_from_camera rotation, unit length
    Projection projection = Projection::perspective;
    float fov_y = 0.785398163f; // radians, in (0, π); perspective only
    float ortho_height = 2.0f;  // full vertical extent in world units; orthographic only
    float near = 0.1f;          // 0 < near < far
    float far = 100.0f;

    // Set by look_at(): the view matrix is then glm::lookAt(position, *target, up) exactly, so
    // vertices land on the same bits as in other renderers built on GLM (llvmpipe_ref).
    std::optional<glm::vec3> target;
    glm::vec3 up{0, 1, 0};

    // A camera at `position` turned by `orientation` (world_from_camera).
    static Camera from_orientation(glm::vec3 position, Quaternion orientation);

    // A camera at `eye` looking at `target`, with `up` giving the roll. Throws
    // std::invalid_argument when eye == target or up is parallel to the view direction.
    static Camera look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up);

    glm::mat4 camera_from_world() const;            // the view matrix
    glm::mat4 clip_from_camera(float aspect) const; // aspect = width / height
    glm::mat4 clip_from_world(float aspect) const {
        return clip_from_camera(aspect) * camera_from_world();
    }
};

} // namespace brougham
