#pragma once
// Exercise 1: the rotation matrix of a unit quaternion (README.md). Write it in
// rotation_matrix.cpp; checks.cpp holds it to brougham's own, and render.cpp draws the
// exercise's scene with it in place of brougham's.

#include <glm/mat3x3.hpp>

#include "brougham/math/quaternion.hpp"

namespace student {

// The matrix M of the rotation the unit quaternion q = (w, x, y, z) performs: M · v rotates the
// column vector v as q v q* does. GLM's matrices are column-major: m[c][r] is row r, column c.
glm::mat3 rotation_matrix(const brougham::Quaternion& q);

} // namespace student
