#include "brougham/math/euler.hpp"

#include <array>
#include <cctype>
#include <initializer_list>
#include <stdexcept>

namespace brougham {

namespace {

// Axis index (0 = X, 1 = Y, 2 = Z) of each step, first applied first.
std::array<int, 3> sequence(EulerOrder order) {
    switch (order) {
    case EulerOrder::XYZ:
        return {0, 1, 2};
    case EulerOrder::XZY:
        return {0, 2, 1};
    case EulerOrder::YXZ:
        return {1, 0, 2};
    case EulerOrder::YZX:
        return {1, 2, 0};
    case EulerOrder::ZXY:
        return {2, 0, 1};
    case EulerOrder::ZYX:
        return {2, 1, 0};
    }
    throw std::invalid_argument("unknown Euler order");
}

} // namespace

std::optional<EulerOrder> parse_euler_order(std::string_view text) {
    if (text.size() != 3) return std::nullopt;
    std::string upper;
    for (char c : text) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (EulerOrder order : {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX,
                             EulerOrder::ZXY, EulerOrder::ZYX})
        if (upper == to_string(order)) return order;
    return std::nullopt;
}

std::string to_string(EulerOrder order) {
    std::string name;
    for (int axis : sequence(order)) name += static_cast<char>('X' + axis);
    return name;
}

Quaternion quaternion_from_euler(glm::vec3 radians, EulerOrder order) {
    // Each step about a fixed world axis multiplies from the left: total = local * total.
    Quaternion total = Quaternion::identity();
    for (int axis : sequence(order)) {
        glm::vec3 unit{0, 0, 0};
        unit[axis] = 1;
        total = Quaternion::from_axis_angle(unit, radians[axis]) * total;
    }
    return total;
}

} // namespace brougham
