#pragma once
// Tests that run the brougham executable: a private temporary folder and a process runner.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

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

    // The names in the folder, sorted.
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(path))
            names.push_back(e.path().filename());
        std::sort(names.begin(), names.end());
        return names;
    }
};

struct ProcessResult {
    int exit_code = -1;
    std::string out, err;
};

// How many lines of a command's output start with `prefix`.
inline int count_lines_starting(const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line);) n += line.starts_with(prefix);
    return n;
}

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

// The environment a test runs brougham in by default: none of the variables that say "this is a
// CI server" (golden/ci_environment.hpp), so a test does not inherit the CI run's CI=true
// (which `check --update` refuses), nor BROUGHAM_THREADS.
inline const std::string clean_environment =
    "env -u CI -u GITHUB_ACTIONS -u GITLAB_CI -u BUILDKITE -u JENKINS_URL -u BROUGHAM_THREADS";

// Runs `brougham <arguments>` with the working directory `dir`, capturing stdout and stderr.
// `environment` prefixes the command (by default clean_environment); pass e.g.
// clean_environment + " CI=true" to set a variable.
inline ProcessResult run_brougham(const TempDir& dir, const std::string& arguments,
                                  const std::string& environment = clean_environment) {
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
