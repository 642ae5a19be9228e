// Exercise 1 with brougham's own function standing in (the instructor's build,
// -DBROUGHAM_EXERCISE_SOLUTIONS=ON): every check passes.
#include "rotation_matrix.hpp"

namespace student {

glm::mat3 rotation_matrix(const brougham::Quaternion& q) {
    return q.to_mat3();
}

} // namespace student
