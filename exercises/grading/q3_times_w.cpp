// A wrong answer to exercise 3: weighting by w where 1/w belongs.
#include "perspective_correct.hpp"

namespace student {

float perspective_correct(const std::array<float, 3>& l, const std::array<float, 3>& w,
                          const std::array<float, 3>& v) {
    return (l[0] * v[0] * w[0] + l[1] * v[1] * w[1] + l[2] * v[2] * w[2]) /
           (l[0] * w[0] + l[1] * w[1] + l[2] * w[2]);
}

} // namespace student
