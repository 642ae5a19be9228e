// `brougham compare` run as a process: exit codes, messages, --json and --diff.
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_process.hpp"

#include "brougham/image/image_io.hpp"

using namespace brougham;
namespace fs = std::filesystem;
using namespace brougham::testing_support;

namespace {

// A 50×40 float EXR; `offset` is added to every value of the pixels [0, changed).
fs::path write_exr(const TempDir& dir, const std::string& name, float offset = 0,
                   std::size_t changed = 0, int width = 50) {
    FloatImage image;
    image.width = width;
    image.height = 40;
    image.channels = {"R", "G", "B"};
    for (std::size_t i = 0; i < image.pixel_count(); ++i)
        for (int c = 0; c < 3; ++c)
            image.values.push_back(0.1f * float(c) + 0.001f * float(i % 300) +
                                   (i < changed ? offset : 0));
    write_float_image(image, dir.path / name);
    return dir.path / name;
}

} // namespace

TEST(CompareCommand, ExitCodesFollowTheDecisionTable) {
    TempDir dir;
    const fs::path ref = write_exr(dir, "ref.exr");
    EXPECT_EQ(run_brougham(dir, "compare " + quoted(write_exr(dir, "same.exr")) + " " + quoted(ref))
                  .exit_code,
              0);
    EXPECT_EQ(run_brougham(dir, "compare " + quoted(write_exr(dir, "warn.exr", 0.003f, 2000)) +
                                    " " + quoted(ref))
                  .exit_code,
              1);
    EXPECT_EQ(run_brougham(dir, "compare " + quoted(write_exr(dir, "fail.exr", 0.5f, 1)) + " " +
                                    quoted(ref))
                  .exit_code,
              2);
    const ProcessResult mismatch = run_brougham(
        dir, "compare " + quoted(write_exr(dir, "small.exr", 0, 0, 49)) + " " + quoted(ref));
    EXPECT_EQ(mismatch.exit_code, 3);
    EXPECT_NE(mismatch.err.find("sizes differ"), std::string::npos) << mismatch.err;
    // Loosened thresholds turn the failure into a pass.
    EXPECT_EQ(run_brougham(dir, "compare " + quoted(dir.path / "fail.exr") + " " + quoted(ref) +
                                    " --fail 1 --hard-fail 1 --warn 1")
                  .exit_code,
              0);
}

TEST(CompareCommand, FileErrorIsOneLineNamingTheFile) {
    TempDir dir;
    const fs::path ref = write_exr(dir, "ref.exr");
    const fs::path missing = dir.path / "missing.png";
    const ProcessResult run = run_brougham(dir, "compare " + quoted(missing) + " " + quoted(ref));
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(run.err.rfind("brougham: error: " + missing.string() + ": ", 0), 0u) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST(CompareCommand, TextOutputNamesTheStatistics) {
    TempDir dir;
    const ProcessResult run =
        run_brougham(dir, "compare " + quoted(write_exr(dir, "fail.exr", 0.5f, 1)) + " " +
                              quoted(write_exr(dir, "ref.exr")));
    for (const char* field : {"mean error:", "max error:", "at pixel (0, 0) channel",
                              "PSNR:", "failing pixels: 1", "verdict:        FAILURE (exit 2)"})
        EXPECT_NE(run.out.find(field), std::string::npos) << field << "\n" << run.out;
}

TEST(CompareCommand, JsonIsOneObject) {
    TempDir dir;
    const ProcessResult run =
        run_brougham(dir, "compare --json " + quoted(write_exr(dir, "fail.exr", 0.5f, 1)) + " " +
                              quoted(write_exr(dir, "ref.exr")));
    EXPECT_EQ(run.exit_code, 2);
    ASSERT_FALSE(run.out.empty());
    EXPECT_EQ(run.out.front(), '{');
    EXPECT_EQ(run.out.substr(run.out.size() - 2), "}\n");
    EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1);
    auto j = nlohmann::json::parse(run.out);
    EXPECT_EQ(j["verdict"], "FAILURE");
    EXPECT_EQ(j["exit_code"], 2);
    EXPECT_EQ(j["max_pixel"], nlohmann::json::array({0, 0}));
    EXPECT_EQ(j["max_channel"], "R");
    EXPECT_EQ(j["failing_pixels"], 1);
    EXPECT_TRUE(j["psnr_db"].is_number()) << run.out;
    EXPECT_EQ(j["thresholds"]["fail"], 0.004);
    // The keys in the documented order.
    const auto ordered = nlohmann::ordered_json::parse(run.out);
    std::vector<std::string> keys;
    for (const auto& [key, value] : ordered.items()) keys.push_back(key);
    EXPECT_EQ(keys, (std::vector<std::string>{"verdict", "exit_code", "width", "height", "channels",
                                              "identical", "mean_error", "rms_error", "psnr_db",
                                              "max_error", "max_pixel", "max_channel",
                                              "failing_pixels", "failing_percent", "warning_pixels",
                                              "pixels", "thresholds"}));

    const ProcessResult same = run_brougham(dir, "compare --json " + quoted(dir.path / "ref.exr") +
                                                     " " + quoted(dir.path / "ref.exr"));
    auto identical = nlohmann::json::parse(same.out);
    EXPECT_EQ(identical["identical"], true) << same.out;
    EXPECT_TRUE(identical["psnr_db"].is_null()) << same.out; // +inf
}

TEST(CompareCommand, DiffIsWrittenAndItsFailureIsAFileError) {
    TempDir dir;
    const std::string pair =
        quoted(write_exr(dir, "fail.exr", 0.5f, 1)) + " " + quoted(write_exr(dir, "ref.exr"));
    EXPECT_EQ(
        run_brougham(dir, "compare " + pair + " --diff " + quoted(dir.path / "diff.png")).exit_code,
        2);
    const FloatImage diff = read_image(dir.path / "diff.png");
    EXPECT_GT(diff.at(0, 0, 0), 0.5f); // the changed pixel is bright
    EXPECT_EQ(diff.at(1, 0, 0) + diff.at(1, 0, 1) + diff.at(1, 0, 2), 0.0f);

    const fs::path nowhere = dir.path / "no-such-folder" / "diff.png";
    const ProcessResult run = run_brougham(dir, "compare " + pair + " --diff " + quoted(nowhere));
    EXPECT_EQ(run.exit_code, 4);
    EXPECT_EQ(run.err.rfind("brougham: error: " + nowhere.string() + ": ", 0), 0u) << run.err;
    EXPECT_FALSE(fs::exists(nowhere.parent_path()));
}

TEST(CompareCommand, UsageErrorsAre64AndHelpShowsTheTable) {
    TempDir dir;
    EXPECT_EQ(run_brougham(dir, "compare only-one.png").exit_code, 64);
    EXPECT_EQ(run_brougham(dir, "compare a.png b.png --fail -1").exit_code, 64);
    const ProcessResult help = run_brougham(dir, "compare --help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("2 FAILURE"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("3 MISMATCH"), std::string::npos);
}
