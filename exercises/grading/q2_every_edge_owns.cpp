// A wrong answer to exercise 2: a right edge function, and every edge owning its samples
// (E >= 0 everywhere) — a sample on a shared edge is drawn by both triangles.
#include "edge_function.hpp"

namespace student {

std::int64_t edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

bool is_top_left(FixedPoint2, FixedPoint2) {
    return true;
}

} // namespace student
