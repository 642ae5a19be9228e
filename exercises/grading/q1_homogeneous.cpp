// A right answer to exercise 1 written otherwise than brougham's: the homogeneous diagonal
// w² + x² − y² − z², built column by column.
#include "rotation_matrix.hpp"

namespace student {

glm::mat3 rotation_matrix(const brougham::Quaternion& q) {
    const float w = q.w, x = q.x, y = q.y, z = q.z;
    const glm::vec3 column0{w * w + x * x - y * y - z * z, 2 * (x * y + w * z),
                            2 * (x * z - w * y)};
    const glm::vec3 column1{2 * (x * y - w * z), w * w - x * x + y * y - z * z,
                            2 * (y * z + w * x)};
    const glm::vec3 column2{2 * (x * z + w * y), 2 * (y * z - w * x),
                            w * w - x * x - y * y + z * z};
    return glm::mat3(column0, column1, column2);
}

} // namespace student
