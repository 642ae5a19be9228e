// A right answer to exercise 3 written otherwise than brougham's: the perspective-correct
// weights λi/wi, normalized, then the blend.
#include "perspective_correct.hpp"

namespace student {

float perspective_correct(const std::array<float, 3>& l, const std::array<float, 3>& w,
                          const std::array<float, 3>& v) {
    const float b0 = l[0] / w[0], b1 = l[1] / w[1], b2 = l[2] / w[2];
    const float sum = b0 + b1 + b2;
    return (b0 / sum) * v[0] + (b1 / sum) * v[1] + (b2 / sum) * v[2];
}

} // namespace student
