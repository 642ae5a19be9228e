// A wrong answer to exercise 2: the edge function in double, exact only while the products fit
// a double's 53 bits — not at the guard band's 2^29 sub-pixel units.
#include "edge_function.hpp"

namespace student {

std::int64_t edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    const double e = (double(b.x) - double(a.x)) * (double(p.y) - double(a.y)) -
                     (double(b.y) - double(a.y)) * (double(p.x) - double(a.x));
    return std::int64_t(e);
}

bool is_top_left(FixedPoint2 a, FixedPoint2 b) {
    return (a.y == b.y && b.x > a.x) || b.y < a.y;
}

} // namespace student
