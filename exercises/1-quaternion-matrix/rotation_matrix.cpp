// Exercise 1: write rotation_matrix (see README.md for the maths and the trap).
#include "rotation_matrix.hpp"

#include "not_implemented.hpp"

namespace student {

glm::mat3 rotation_matrix(const brougham::Quaternion& q) {
    (void)q;
    throw exercise::not_implemented("student::rotation_matrix");
}

} // namespace student
