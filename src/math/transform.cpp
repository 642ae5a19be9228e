#include "brougham/math/transform.hpp"

#include <glm/matrix.hpp>

namespace brougham {

glm::mat4 Transform::world_from_object() const {
    return world_from_object_with(orientation.to_mat3());
}

glm::mat4 Transform::world_from_object_with(const glm::mat3& rotation) const {
    glm::mat4 m(1.0f);
    // Columns of R · S are R's columns scaled; the translation is the last column.
    for (int c = 0; c < 3; ++c) m[c] = glm::vec4(rotation[c] * scale[c], 0.0f);
    m[3] = glm::vec4(position, 1.0f);
    return m;
}

glm::mat3 Transform::normal_matrix() const {
    return normal_matrix_of(world_from_object());
}

glm::mat3 normal_matrix_of(const glm::mat4& world_from_object) {
    return glm::transpose(glm::inverse(glm::mat3(world_from_object)));
}

} // namespace brougham
