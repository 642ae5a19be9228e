// A wrong answer to exercise 1: the right rows, stored as m[row][column] — GLM reads that as the
// transpose, the inverse rotation.
#include "rotation_matrix.hpp"

namespace student {

glm::mat3 rotation_matrix(const brougham::Quaternion& q) {
    const float w = q.w, x = q.x, y = q.y, z = q.z;
    glm::mat3 m;
    m[0] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)};
    m[1] = {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)};
    m[2] = {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)};
    return m;
}

} // namespace student
