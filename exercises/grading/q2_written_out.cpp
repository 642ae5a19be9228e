// A right answer to exercise 2 written otherwise than brougham's: the cross product of
// (p − a) and (b − a), and the rule spelt out edge by edge.
#include "edge_function.hpp"

namespace student {

std::int64_t edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    const std::int64_t ex = b.x - a.x, ey = b.y - a.y, px = p.x - a.x, py = p.y - a.y;
    return ex * py - ey * px;
}

bool is_top_left(FixedPoint2 a, FixedPoint2 b) {
    const bool horizontal = a.y == b.y;
    const bool top = horizontal && b.x > a.x; // y down: the top edge runs right
    const bool left = b.y < a.y;              // running up: the inside is on its right
    return top || left;
}

} // namespace student
