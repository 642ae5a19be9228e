// Exercise 3: write perspective_correct (see README.md for the maths and the trap).
#include "perspective_correct.hpp"

#include "not_implemented.hpp"

namespace student {

float perspective_correct(const std::array<float, 3>& screen_weights,
                          const std::array<float, 3>& clip_w, const std::array<float, 3>& values) {
    (void)screen_weights, (void)clip_w, (void)values;
    throw exercise::not_implemented("student::perspective_correct");
}

} // namespace student
