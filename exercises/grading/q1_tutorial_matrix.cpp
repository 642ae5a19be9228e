// A wrong answer to exercise 1: the tutorial's unit-quaternion matrix exactly as it prints it,
// row by row, with its two yz signs swapped (docs/quaternions.md).
#include "rotation_matrix.hpp"

namespace student {

glm::mat3 rotation_matrix(const brougham::Quaternion& q) {
    const float w = q.w, x = q.x, y = q.y, z = q.z;
    const float rows[3][3] = {
        {1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y},
        {2 * x * y + 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z + 2 * w * x},
        {2 * x * z - 2 * w * y, 2 * y * z - 2 * w * x, 1 - 2 * x * x - 2 * y * y},
    };
    glm::mat3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c];
    return m;
}

} // namespace student
