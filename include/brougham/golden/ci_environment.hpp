#pragma once
// Whether the process runs on a CI server, read from its environment: `brougham check
// --update` is refused there (goldens are made and reviewed on purpose, not as a side effect of
// a pipeline) unless `--allow-update-in-ci` asks for it.
//
// A variable counts when it is set, non-empty and not "false" or "0" (in any case), so CI=false
// (a way to say "not CI") and CI= do not count, and GITHUB_ACTIONS=true counts without CI. The
// variables, in the order they are looked at: CI (set by GitHub Actions, GitLab CI, Buildkite,
// Travis, CircleCI, …), GITHUB_ACTIONS, GITLAB_CI, BUILDKITE, JENKINS_URL (Jenkins sets no CI).

#include <functional>
#include <string>

namespace brougham {

using EnvironmentLookup = std::function<const char*(const char* name)>;

// The variables above, in order.
inline constexpr const char* ci_variables[] = {"CI", "GITHUB_ACTIONS", "GITLAB_CI", "BUILDKITE",
                                               "JENKINS_URL"};

// Whether one variable's value counts (see above); null is not set.
bool ci_value_counts(const char* value);

// "NAME=value" of the first variable that counts, or empty when none does. `lookup` defaults
// to the process's environment (std::getenv).
std::string ci_server_variable(const EnvironmentLookup& lookup = {});

} // namespace brougham
