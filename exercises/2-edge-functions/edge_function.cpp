// Exercise 2: write edge_function and is_top_left (see README.md for the maths and the trap).
#include "edge_function.hpp"

#include "not_implemented.hpp"

namespace student {

std::int64_t edge_function(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    (void)a, (void)b, (void)p;
    throw exercise::not_implemented("student::edge_function");
}

bool is_top_left(FixedPoint2 a, FixedPoint2 b) {
    (void)a, (void)b;
    throw exercise::not_implemented("student::is_top_left");
}

} // namespace student
