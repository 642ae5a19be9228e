// A wrong answer to exercise 3: the screen-space (affine) blend, ignoring w.
#include "perspective_correct.hpp"

namespace student {

float perspective_correct(const std::array<float, 3>& l, const std::array<float, 3>&,
                          const std::array<float, 3>& v) {
    return l[0] * v[0] + l[1] * v[1] + l[2] * v[2];
}

} // namespace student
