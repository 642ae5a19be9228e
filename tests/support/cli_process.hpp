#pragma once
// Tests that run the brougham executable: a private temporary folder and a process runner.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

namespace brougham::testing_support {

// A fresh folder under the system temp dir, named after the running test, removed at the end.
struct TempDir {
    std::filesystem::path path;
    TempDir() {
        const auto* info = testing::UnitTest::GetInstance()->current_test_info();
        path = std::filesystem::temp_directory_path() /
               ("brougham-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
                std::to_string(std::random_device{}()));
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

struct ProcessResult {
    int exit_code = -1;
    std::string out, err;
};

inline std::string read_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

inline std::string quoted(const std::filesystem::path& p) {
    return "'" + p.string() + "'";
}

// Runs `brougham <arguments>` with the working directory `dir` (and extra environment
// assignments such as "CI=true"), capturing stdout and stderr.
inline ProcessResult run_brougham(const TempDir& dir, const std::string& arguments,
                                  const std::string& environment = "") {
    const std::filesystem::path out = dir.path / ".stdout", err = dir.path / ".stderr";
    const std::string command = "cd " + quoted(dir.path) + " && " + environment + " '" +
                                BROUGHAM_EXECUTABLE + "' " + arguments + " >" + quoted(out) +
                                " 2>" + quoted(err) + " </dev/null";
    const int status = std::system(command.c_str());
    ProcessResult run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = read_file(out);
    run.err = read_file(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return run;
}

} // namespace brougham::testing_support
