// `brougham quat`, run as a user runs it: --json checked against GLM, errors and exit codes.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#define GLM_ENABLE_EXPERIMENTAL // glm/gtx/euler_angles.hpp is an experimental extension
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <gtest/gtest.h>

#include "support/quaternion_oracle.hpp"

namespace brougham {
namespace {

struct CommandRun {
    int exit_code = -1;
    std::string out, err;
};

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

CommandRun run_quat(const std::string& args) {
    // One file pair per process: ctest runs the tests of this binary concurrently.
    const std::string stem = testing::TempDir() + "/quat_" + std::to_string(getpid());
    const std::string out = stem + "_out.txt", err = stem + "_err.txt";
    const std::string command = std::string("'") + BROUGHAM_EXECUTABLE + "' quat " + args + " >'" +
                                out + "' 2>'" + err + "'";
    const int status = std::system(command.c_str());
    CommandRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    std::remove(out.c_str());
    std::remove(err.c_str());
    return r;
}

// The numbers in the JSON value of `key` (an array, possibly nested, or one number), in order.
std::vector<double> json_numbers(const std::string& json, const std::string& key) {
    const std::size_t k = json.find("\"" + key + "\":");
    if (k == std::string::npos) return {};
    std::size_t i = k + key.size() + 3;
    std::vector<double> values;
    int depth = 0;
    for (; i < json.size(); ++i) {
        const char c = json[i];
        if (c == '[')
            ++depth;
        else if (c == ']') {
            if (--depth == 0) break;
        } else if (c == ',' || c == '}') {
            if (depth == 0) break;
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            char* end = nullptr;
            values.push_back(std::strtod(json.c_str() + i, &end));
            i = static_cast<std::size_t>(end - json.c_str()) - 1;
        }
    }
    return values;
}

// Checks one --json answer against the rotation GLM computes.
void expect_json_matches(const CommandRun& r, const glm::quat& expected, const std::string& what) {
    ASSERT_EQ(r.exit_code, 0) << what << ": " << r.err;
    const std::vector<double> q = json_numbers(r.out, "quaternion");
    const std::vector<double> m = json_numbers(r.out, "matrix");
    const std::vector<double> axis = json_numbers(r.out, "axis");
    const std::vector<double> angle = json_numbers(r.out, "angle_deg");
    ASSERT_EQ(q.size(), 4u) << r.out;
    ASSERT_EQ(m.size(), 9u) << r.out;
    ASSERT_EQ(axis.size(), 3u) << r.out;
    ASSERT_EQ(angle.size(), 1u) << r.out;
    // q or −q: both are the rotation; the command may print either.
    const double sign =
        q[0] * expected.w + q[1] * expected.x + q[2] * expected.y + q[3] * expected.z < 0 ? -1 : 1;
    EXPECT_NEAR(sign * q[0], expected.w, 1e-5) << what;
    EXPECT_NEAR(sign * q[1], expected.x, 1e-5) << what;
    EXPECT_NEAR(sign * q[2], expected.y, 1e-5) << what;
    EXPECT_NEAR(sign * q[3], expected.z, 1e-5) << what;
    const glm::mat3 g = glm::mat3_cast(expected);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            EXPECT_NEAR(m[3 * row + col], g[col][row], 1e-5) << what << " row " << row;
    // The axis/angle printed back is the same rotation.
    const glm::quat back =
        glm::angleAxis(float(angle[0] * std::numbers::pi / 180),
                       glm::vec3(float(axis[0]), float(axis[1]), float(axis[2])));
    EXPECT_LE(test::max_abs_diff(glm::mat3_cast(back), g), 1e-5f) << what;
    EXPECT_GE(angle[0], 0.0);
    EXPECT_LE(angle[0], 180.0);
}

std::string triple(glm::vec3 v) {
    std::ostringstream s;
    s.precision(9);
    s << v.x << ',' << v.y << ',' << v.z;
    return s.str();
}

TEST(QuatCommand, AxisAngleJsonMatchesGlm) {
    test::RandomCases random(70);
    for (int i = 0; i < 32; ++i) {
        const glm::vec3 axis = random.axis();
        const float degrees = random.uniform(-360, 360);
        const std::string args = "--axis " + triple(axis) + " --angle " + std::to_string(degrees);
        const glm::quat expected = glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
        expect_json_matches(run_quat(args + " --json"), expected, args);
    }
}

TEST(QuatCommand, QuaternionJsonIsNormalizedAndMatchesGlm) {
    const CommandRun r = run_quat("--quaternion 2,0,0,2 --json");
    expect_json_matches(r, glm::normalize(glm::quat(2, 0, 0, 2)), "--quaternion 2,0,0,2");
    EXPECT_NE(r.err.find("brougham: warning: --quaternion:"), std::string::npos) << r.err;
    const CommandRun unit = run_quat("--quaternion 0.5,0.5,0.5,0.5 --json");
    expect_json_matches(unit, glm::quat(0.5f, 0.5f, 0.5f, 0.5f), "unit quaternion");
    EXPECT_EQ(unit.err, ""); // unit input: nothing to warn about
}

TEST(QuatCommand, EulerJsonIsExtrinsicInTheOrderGiven) {
    // Extrinsic XYZ (X first, about world axes) is GLM's Z·Y·X product.
    const glm::vec3 r = glm::radians(glm::vec3(30, -45, 60));
    const glm::quat expected = glm::quat_cast(glm::mat3(glm::eulerAngleZYX(r.z, r.y, r.x)));
    expect_json_matches(run_quat("--euler 30,-45,60 --order XYZ --json"), expected, "XYZ");
    expect_json_matches(run_quat("--euler 30,-45,60 --json"), expected, "default order");
    const glm::quat zyx = glm::quat_cast(glm::mat3(glm::eulerAngleXYZ(r.x, r.y, r.z)));
    expect_json_matches(run_quat("--euler 30,-45,60 --order zyx --json"), zyx, "ZYX");
}

TEST(QuatCommand, TextShowsSixDecimalsBasisAndAxisAngle) {
    const CommandRun r = run_quat("--axis 0,0,1 --angle 90");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("0.707107"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("x -> (0.000000, 1.000000, 0.000000)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("axis (0.000000, 0.000000, 1.000000), angle 90 degrees"),
              std::string::npos)
        << r.out;
}

// Angles print rounded to what a float rotation carries, so float noise never reads as a
// result: 540° is half a turn (180, not 179.999939), 720° none at all (0, not 0.000010, with
// the identity's +x axis); the quaternion keeps its sign, which shows the double cover (360°
// is w = −1).
TEST(QuatCommand, AnglesAreRoundedAndTheQuaternionKeepsItsSign) {
    const struct {
        const char* args;
        const char* axis_angle;
        const char* quaternion;
    } cases[] = {
        {"--axis 0,1,0 --angle 540",
         "axis/angle: axis (0.000000, -1.000000, 0.000000), angle 180 degrees",
         "(0.000000, 0.000000, -1.000000, 0.000000)"},
        {"--axis 0,1,0 --angle 720",
         "axis/angle: axis (1.000000, 0.000000, 0.000000), angle 0 degrees",
         "(1.000000, 0.000000, "},
        {"--axis 0,1,0 --angle 360", "), angle 0 degrees\n", "(-1.000000, 0.000000, "},
        {"--axis 1,1,1 --angle 120", "), angle 120 degrees\n", "(0.500000, 0.500000, "},
        {"--axis 1,0,0 --angle 33.333", "), angle 33.333 degrees\n", "(0.957990, "},
    };
    for (const auto& c : cases) {
        const CommandRun r = run_quat(c.args);
        ASSERT_EQ(r.exit_code, 0) << c.args << ": " << r.err;
        EXPECT_NE(r.out.find(c.axis_angle), std::string::npos) << c.args << "\n" << r.out;
        EXPECT_NE(r.out.find("unit quaternion (w, x, y, z): " + std::string(c.quaternion)),
                  std::string::npos)
            << c.args << "\n"
            << r.out;
    }
    const std::vector<double> angle =
        json_numbers(run_quat("--axis 0,1,0 --angle 540 --json").out, "angle_deg");
    ASSERT_EQ(angle.size(), 1u);
    EXPECT_EQ(angle[0], 180.0);
}

TEST(QuatCommand, TutorialMarksExactlyTheTwoWrongEntries) {
    const CommandRun r = run_quat("--axis 1,0,0 --angle 90 --tutorial");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The tutorial's row 2 ends in +1 (should be −1) and its row 3 has −1 in column 2.
    EXPECT_NE(r.out.find("1.000000*]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("-1.000000*"), std::string::npos) << r.out;
    // Count the marks in the matrix lines (those starting with '['): exactly two.
    std::size_t marks = 0;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("[", 0) == 0)
            for (char c : line) marks += c == '*';
    EXPECT_EQ(marks, 2u) << r.out;
    const CommandRun json = run_quat("--axis 1,2,3 --angle 40 --tutorial --json");
    const std::vector<double> t = json_numbers(json.out, "tutorial_matrix");
    const std::vector<double> m = json_numbers(json.out, "matrix");
    ASSERT_EQ(t.size(), 9u) << json.out;
    EXPECT_EQ(t[5], m[7]); // row 2 col 3 and row 3 col 2 swapped
    EXPECT_EQ(t[7], m[5]);
}

TEST(QuatCommand, BadInputIsAnErrorNamingTheOption) {
    const struct {
        const char* args;
        const char* message;
    } cases[] = {
        {"--axis 0,0,0 --angle 30", "brougham: error: --axis: "},
        {"--axis 1,2 --angle 30", "brougham: error: --axis: expected 3"},
        {"--axis 1,2,3,4 --angle 30", "brougham: error: --axis: expected 3"},
        {"--axis nan,0,1 --angle 30", "brougham: error: --axis: "},
        {"--axis 1,abc,0 --angle 30", "brougham: error: --axis: "},
        {"--axis 1,0,0 --angle nan", "brougham: error: --angle: "},
        {"--quaternion 0,0,0,0", "brougham: error: --quaternion: "},
        {"--quaternion 1,0,0", "brougham: error: --quaternion: expected 4"},
        {"--euler 1,2,3 --order XYX", "brougham: error: --order: "},
    };
    for (const auto& c : cases) {
        const CommandRun r = run_quat(c.args);
        EXPECT_EQ(r.exit_code, 64) << c.args; // the argument is what is wrong: a usage error
        EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << c.args << ": " << r.err;
        EXPECT_EQ(r.out, "") << c.args;
    }
}

TEST(QuatCommand, UsageErrorsExit64) {
    for (const char* args : {"", "--axis 1,0,0", "--angle 30",
                             "--axis 1,0,0 --angle 3 --quaternion 1,0,0,0", "--bogus"})
        EXPECT_EQ(run_quat(args).exit_code, 64) << args;
}

TEST(QuatCommand, QuietSilencesTheWarningAndVerboseSaysHowTheInputWasRead) {
    const CommandRun warned = run_quat("--quaternion 2,0,0,0");
    EXPECT_EQ(warned.exit_code, 0);
    EXPECT_EQ(warned.err, "brougham: warning: --quaternion: |q| = 2.000000, normalized\n");
    const CommandRun quiet = run_quat("--quaternion 2,0,0,0 -q");
    EXPECT_EQ(quiet.exit_code, 0);
    EXPECT_EQ(quiet.err, "");
    EXPECT_EQ(quiet.out, warned.out);
    const CommandRun verbose = run_quat("--euler 10,20,30 -v");
    EXPECT_EQ(verbose.exit_code, 0);
    EXPECT_EQ(verbose.err, "quat: Euler angles x 10, y 20, z 30 degrees about the world axes, in "
                           "the order given\n");
}

} // namespace
} // namespace brougham
