// Exercise 2 with brougham's own functions standing in (the instructor's build,
// -DBROUGHAM_EXERCISE_SOLUTIONS=ON): every check passes.
#include "edge_function.hpp"

#include "brougham/raster/edge_function.hpp"

namespace student {

std::int64_t edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    return brougham::raster::EdgeFunction::from(a, b).at(p.x, p.y);
}

bool is_top_left(FixedPoint2 a, FixedPoint2 b) {
    return brougham::raster::EdgeFunction::from(a, b).bias == 0;
}

} // namespace student
