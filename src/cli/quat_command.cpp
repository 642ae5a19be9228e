// `brougham quat`: a rotation given as axis/angle, quaternion or Euler angles, printed for
// students: the unit quaternion, its matrix, the rotated basis and the axis/angle back, and
// (--tutorial) the tutorial's printed matrix beside the correct one.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>

#include "brougham/core/diagnostics.hpp"
#include "brougham/math/euler.hpp"
#include "brougham/math/quaternion.hpp"
#include "cli/command.hpp"
#include "cli/console.hpp"
#include "cli/option_checks.hpp"
#include "cli/usage_error.hpp"

namespace brougham::cli {

namespace {

struct QuatOptions {
    std::string axis, angle, quaternion, euler;
    EulerOrder order = EulerOrder::XYZ;
    bool json = false;
    bool tutorial = false;
    Verbosity verbosity = Verbosity::normal;
};

constexpr float degrees_per_radian = 180.0f / std::numbers::pi_v<float>;

constexpr const char* euler_help = R"(Euler angles (--euler x,y,z --order XYZ):
  x, y, z are the angles in degrees about the X, Y and Z axes, named by axis.
  --order gives the sequence they are applied in, each about the fixed world
  axes (extrinsic): XYZ turns about world X first, then world Y, then world Z,
  q = qz * qy * qx (the tutorial's total = local * total). That is the same
  rotation as intrinsic Z, then Y', then X''. Blender's XYZ Euler is this
  convention; three.js and glm::eulerAngleXYZ read the letters intrinsically.
  Orders: XYZ XZY YXZ YZX ZXY ZYX.)";

// Fixed-point text with 6 decimals and no "-0.000000".
std::string fixed(float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6f", std::fabs(v) < 5e-7f ? 0.0f : v);
    return buffer;
}

// `v` rounded to `decimals` places, without trailing zeros and without "-0": half a turn
// computed in float is 179.99994°, and reads "180".
std::string rounded(double v, int decimals) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    std::string text = buffer;
    if (text.find('.') != std::string::npos) {
        text.erase(text.find_last_not_of('0') + 1);
        if (text.back() == '.') text.pop_back();
    }
    return text == "-0" ? "0" : text;
}

// A printed angle: degrees to 3 decimals. A float rotation carries about 7 significant digits
// (540° becomes 9.424778 rad, and its half-angle's cosine 4.9e-7 instead of 0), so an angle is
// good to about 1e-4 degrees; the last digits are noise and are not printed as if they meant
// something.
constexpr int angle_decimals = 3;

// The axis/angle to print: the angle rounded; when it rounds to 0 the axis means nothing and
// is +x, as Quaternion::axis() gives for the identity.
struct AxisAngle {
    glm::vec3 axis;
    double degrees;
};
AxisAngle printed_axis_angle(const Quaternion& q) {
    const double scale = std::pow(10.0, angle_decimals);
    const double degrees = std::round(double(q.angle()) * degrees_per_radian * scale) / scale;
    return {degrees == 0 ? glm::vec3(1, 0, 0) : q.axis(), degrees};
}

// Parses `count` comma-separated finite numbers; errors name the option (usage errors: the
// argument is what is wrong).
std::vector<float> parse_numbers(const std::string& option, const std::string& text,
                                 std::size_t count, const char* shape) {
    std::vector<float> values;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        std::string field =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const std::size_t first = field.find_first_not_of(" \t");
        const std::size_t last = field.find_last_not_of(" \t");
        field = first == std::string::npos ? "" : field.substr(first, last - first + 1);
        double value = 0;
        const char* end = field.data() + field.size();
        const auto [ptr, ec] = std::from_chars(field.data(), end, value);
        if (field.empty() || ec != std::errc() || ptr != end)
            throw UsageError(option + ": '" + field + "' is not a number (expected " + shape + ")");
        if (!std::isfinite(value) || !std::isfinite(static_cast<float>(value)))
            throw UsageError(option + ": '" + field + "' is not a finite number");
        values.push_back(static_cast<float>(value));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (values.size() != count)
        throw UsageError(option + ": expected " + std::to_string(count) +
                         " comma-separated numbers (" + shape + "), got " +
                         std::to_string(values.size()));
    return values;
}

// The rotation the options describe, as a unit quaternion.
Quaternion input_rotation(const QuatOptions& o, Console& console) {
    if (!o.axis.empty()) {
        const std::vector<float> a = parse_numbers("--axis", o.axis, 3, "x,y,z");
        const float degrees = parse_numbers("--angle", o.angle, 1, "degrees")[0];
        if (a[0] == 0 && a[1] == 0 && a[2] == 0)
            throw UsageError("--axis: the zero vector has no direction");
        console.detail("quat: axis (" + fixed(a[0]) + ", " + fixed(a[1]) + ", " + fixed(a[2]) +
                       ") normalized, angle " + rounded(degrees, angle_decimals) + " degrees");
        return Quaternion::from_axis_angle({a[0], a[1], a[2]}, degrees / degrees_per_radian);
    }
    if (!o.quaternion.empty()) {
        const std::vector<float> v = parse_numbers("--quaternion", o.quaternion, 4, "w,x,y,z");
        const Quaternion q{v[0], v[1], v[2], v[3]};
        if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)
            throw UsageError("--quaternion: the zero quaternion is no rotation");
        const Quaternion unit = q.normalized();
        if (!std::isfinite(unit.w + unit.x + unit.y + unit.z))
            throw UsageError("--quaternion: components too large or too small to normalize");
        const float length = std::sqrt(q.norm2());
        if (std::fabs(length - 1) > 1e-3f)
            console.warning("--quaternion: |q| = " + std::to_string(length) + ", normalized");
        else
            console.detail("quat: |q| = " + std::to_string(length) + ", normalized");
        return unit;
    }
    const std::vector<float> e = parse_numbers("--euler", o.euler, 3, "x,y,z in degrees");
    console.detail("quat: Euler angles x " + rounded(e[0], angle_decimals) + ", y " +
                   rounded(e[1], angle_decimals) + ", z " + rounded(e[2], angle_decimals) +
                   " degrees about the world axes, in the order given");
    return quaternion_from_euler(glm::vec3(e[0], e[1], e[2]) / degrees_per_radian, o.order);
}

// The tutorial prints 2yz + 2wx at row 2, column 3 and 2yz − 2wx at row 3, column 2: the
// correct entries swapped. Every other entry agrees for a unit quaternion.
glm::mat3 tutorial_matrix(const glm::mat3& correct) {
    glm::mat3 m = correct; // m[column][row]
    std::swap(m[2][1], m[1][2]);
    return m;
}

// Frobenius norm of M·Mᵀ − I: 0 exactly for an orthogonal matrix.
float orthogonality_error(const glm::mat3& m) {
    float sum = 0;
    for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) {
            float dot = 0; // row r · row s; m[c][r] is row r, column c
            for (int c = 0; c < 3; ++c) dot += m[c][r] * m[c][s];
            const float e = dot - (r == s ? 1.0f : 0.0f);
            sum += e * e;
        }
    return std::sqrt(sum);
}

// The float as the double its shortest round-trip decimal names, so the JSON prints that
// decimal ("0.5", "0.7071068"), which reads back as the same float; -0 prints as 0.
double exact(float v) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, v == 0 ? 0.0f : v).ptr;
    double value = 0;
    std::from_chars(text, end, value);
    return value;
}

nlohmann::ordered_json json_row(float a, float b, float c) {
    return {exact(a), exact(b), exact(c)};
}

// Row by row, as printed (m is column-major).
nlohmann::ordered_json json_matrix(const glm::mat3& m) {
    return {json_row(m[0][0], m[1][0], m[2][0]), json_row(m[0][1], m[1][1], m[2][1]),
            json_row(m[0][2], m[1][2], m[2][2])};
}

// One printed matrix row; `mark` flags entries (by column) with '*'.
std::string text_row(const glm::mat3& m, int row, const bool mark[3]) {
    std::string s = "[";
    for (int c = 0; c < 3; ++c) {
        char cell[32];
        std::snprintf(cell, sizeof cell, " %10s%c", fixed(m[c][row]).c_str(), mark[c] ? '*' : ' ');
        s += cell;
    }
    return s + "]";
}

void print_json(const QuatOptions& o, const Quaternion& q) {
    const glm::mat3 m = q.to_mat3();
    const AxisAngle printed = printed_axis_angle(q);
    nlohmann::ordered_json j;
    j["quaternion"] = {exact(q.w), exact(q.x), exact(q.y), exact(q.z)};
    j["matrix"] = json_matrix(m);
    j["axis"] = json_row(printed.axis.x, printed.axis.y, printed.axis.z);
    j["angle_deg"] = printed.degrees;
    if (o.tutorial) {
        j["tutorial_matrix"] = json_matrix(tutorial_matrix(m));
        j["tutorial_wrong_entries"] = {{2, 3}, {3, 2}}; // 1-based (row, column)
    }
    std::cout << j.dump() << '\n';
}

void print_text(const QuatOptions& o, const Quaternion& q) {
    const glm::mat3 m = q.to_mat3();
    const bool none[3] = {false, false, false};
    std::cout << "unit quaternion (w, x, y, z): (" << fixed(q.w) << ", " << fixed(q.x) << ", "
              << fixed(q.y) << ", " << fixed(q.z) << ")\n"
              << "  -q = (" << fixed(-q.w) << ", " << fixed(-q.x) << ", " << fixed(-q.y) << ", "
              << fixed(-q.z) << ") is the same rotation; w = cos(angle/2)\n\n";

    if (o.tutorial) {
        const glm::mat3 t = tutorial_matrix(m);
        const bool row2[3] = {false, false, true}, row3[3] = {false, true, false};
        std::cout
            << "correct matrix (p' = M p)                 the tutorial's matrix, as printed\n";
        for (int r = 0; r < 3; ++r)
            std::cout << text_row(m, r, none) << "    "
                      << text_row(t, r,
                                  r == 1   ? row2
                                  : r == 2 ? row3
                                           : none)
                      << '\n';
        std::cout << "* wrong in the tutorial: row 2, column 3 must be 2yz - 2wx and row 3,\n"
                     "  column 2 must be 2yz + 2wx; it prints them with the signs of 2wx swapped.\n"
                     "  About x alone it turns the wrong way; about any other axis with wx != 0\n"
                     "  it is not a rotation at all. Here |M*M^T - I| = "
                  << fixed(orthogonality_error(t)) << " (0 for a rotation).";
        if (q.w * q.x == 0) std::cout << " wx = 0, so the two agree.";
        std::cout << "\n\n";
    } else {
        std::cout << "rotation matrix (column vectors, p' = M p):\n";
        for (int r = 0; r < 3; ++r) std::cout << "  " << text_row(m, r, none) << '\n';
        std::cout << '\n';
    }

    std::cout << "rotated basis vectors (the matrix's columns):\n";
    const char* names[3] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c)
        std::cout << "  " << names[c] << " -> (" << fixed(m[c][0]) << ", " << fixed(m[c][1]) << ", "
                  << fixed(m[c][2]) << ")\n";
    const AxisAngle printed = printed_axis_angle(q);
    std::cout << "\naxis/angle: axis (" << fixed(printed.axis.x) << ", " << fixed(printed.axis.y)
              << ", " << fixed(printed.axis.z) << "), angle "
              << rounded(printed.degrees, angle_decimals) << " degrees\n";
}

int run_quat(const QuatOptions& o) {
    Console console(o.verbosity);
    const Quaternion q = input_rotation(o, console);
    if (o.json)
        print_json(o, q);
    else
        print_text(o, q);
    return 0;
}

} // namespace

Subcommand add_quat_command(CLI::App& app) {
    auto options = std::make_shared<QuatOptions>();
    CLI::App* sub = app.add_subcommand(
        "quat", "Print a rotation as unit quaternion, matrix, rotated basis and axis/angle");
    sub->footer(euler_help);
    auto* input = sub->add_option_group("input", "exactly one way to give the rotation");
    CLI::Option* axis =
        input->add_option("--axis", options->axis, "rotation axis x,y,z (any non-zero length)")
            ->type_name("X,Y,Z");
    input
        ->add_option("--quaternion", options->quaternion,
                     "quaternion w,x,y,z (normalized; a warning if |q| is not 1)")
        ->type_name("W,X,Y,Z");
    CLI::Option* euler =
        input->add_option("--euler", options->euler, "Euler angles x,y,z in degrees (see below)")
            ->type_name("X,Y,Z");
    input->require_option(1);
    sub->add_option("--angle", options->angle, "rotation angle in degrees, with --axis")
        ->type_name("DEGREES")
        ->needs(axis);
    add_choice_option(sub, "--order", options->order,
                      {{"XYZ", EulerOrder::XYZ},
                       {"XZY", EulerOrder::XZY},
                       {"YXZ", EulerOrder::YXZ},
                       {"YZX", EulerOrder::YZX},
                       {"ZXY", EulerOrder::ZXY},
                       {"ZYX", EulerOrder::ZYX}},
                      "Euler order", "Euler order, with --euler (default XYZ)")
        ->needs(euler);
    axis->needs(sub->get_option("--angle"));
    sub->add_flag("--json", options->json,
                  R"(one JSON object: {"quaternion": [w,x,y,z], "matrix": [[row0],[row1],[row2]],)"
                  R"( "axis": [x,y,z], "angle_deg": a})");
    sub->add_flag("--tutorial", options->tutorial,
                  "print the tutorial's matrix beside the correct one, wrong entries marked");
    add_verbosity_flags(sub, options->verbosity);
    return {sub, [options] { return run_quat(*options); }};
}

} // namespace brougham::cli
