#pragma once
// Option values checked with messages a user reads, not CLI11's: a rejected value reads
// "brougham: error: --fail: must be ≥ 0 (got '-1')" (main.cpp puts the option's name and the
// prefix in front), and the help shows each option's value as a word (`--width PIXELS`) or, for
// a choice, every name it accepts (`--view shaded|depth|…`). The checks run on the text before
// CLI11 converts it, so CLI11's own conversion messages never appear.

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

#include "cli/console.hpp"

namespace brougham::cli {

// An integer in [lo, hi]: "must be an integer from 1 to 16384 (got '0')".
CLI::Validator integer_from(long long lo, long long hi);
// A finite number ≥ lo: "must be a number ≥ 0 (got '-1')".
CLI::Validator number_at_least(double lo);
// A finite number in [lo, hi]: "must be a number from 0 to 100 (got '200')".
CLI::Validator number_from(double lo, double hi);

// The message for a value outside `names` (case-insensitive), or empty when it is one:
// "unknown view 'shadd' (did you mean 'shaded'? known: shaded, depth, …)".
std::string unknown_choice(const std::string& value, const std::vector<std::string>& names,
                           const std::string& what);

// The index of `value` in `names`, ignoring case; names.size() when absent.
std::size_t choice_index(const std::string& value, const std::vector<std::string>& names);

// An option taking one of `choices` (matched ignoring case) into `target`; its help value is
// the names joined by '|', and a wrong name is rejected with unknown_choice(…, what).
template <class Enum>
CLI::Option* add_choice_option(CLI::App* sub, const std::string& name, Enum& target,
                               std::vector<std::pair<std::string, Enum>> choices,
                               const std::string& what, const std::string& description) {
    std::vector<std::string> names;
    for (const auto& choice : choices) names.push_back(choice.first);
    std::string joined;
    for (const std::string& n : names) joined += (joined.empty() ? "" : "|") + n;
    CLI::Option* option = sub->add_option_function<std::string>(
        name,
        [&target, choices, names](const std::string& value) {
            target = choices[choice_index(value, names)].second;
        },
        description);
    option->type_name(joined);
    option->check(CLI::Validator(
        [names, what](std::string& value) { return unknown_choice(value, names, what); }, ""));
    return option;
}

// -q/--quiet and -v/--verbose on a subcommand (they exclude each other).
void add_verbosity_flags(CLI::App* sub, Verbosity& verbosity);

} // namespace brougham::cli
