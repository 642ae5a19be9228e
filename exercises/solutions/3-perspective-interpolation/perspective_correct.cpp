// Exercise 3 with brougham's own function standing in (the instructor's build,
// -DBROUGHAM_EXERCISE_SOLUTIONS=ON): every check passes.
#include "perspective_correct.hpp"

#include "brougham/raster/reference_hooks.hpp"

namespace student {

float perspective_correct(const std::array<float, 3>& screen_weights,
                          const std::array<float, 3>& clip_w, const std::array<float, 3>& values) {
    return brougham::raster::interpolate_perspective(screen_weights, clip_w, values);
}

} // namespace student
