// A wrong answer to exercise 2: the top-left rule written for y pointing up — "top" running
// left and "left" running down, which is the bottom-right rule in brougham's y-down window.
#include "edge_function.hpp"

namespace student {

std::int64_t edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

bool is_top_left(FixedPoint2 a, FixedPoint2 b) {
    return (a.y == b.y && b.x < a.x) || b.y > a.y;
}

} // namespace student
