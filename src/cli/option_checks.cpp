#include "cli/option_checks.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "brougham/core/nearest_key.hpp"

namespace brougham::cli {

namespace {

std::string lowercase(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A bound as people write it: 0, 100, 0.5, 16384.
std::string bound(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.15g", v);
    return buffer;
}

bool parse_number(const std::string& text, double& value) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return !text.empty() && ec == std::errc() && ptr == end && std::isfinite(value);
}

} // namespace

CLI::Validator integer_from(long long lo, long long hi) {
    const std::string rule =
        "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    return CLI::Validator(
        [lo, hi, rule](std::string& text) -> std::string {
            long long value = 0;
            const char* end = text.data() + text.size();
            const auto [ptr, ec] = std::from_chars(text.data(), end, value);
            if (text.empty() || ec != std::errc() || ptr != end || value < lo || value > hi)
                return rule + " (got '" + text + "')";
            return {};
        },
        "");
}

CLI::Validator number_at_least(double lo) {
    const std::string rule = "must be a number \u2265 " + bound(lo);
    return CLI::Validator(
        [lo, rule](std::string& text) -> std::string {
            double value = 0;
            if (!parse_number(text, value) || value < lo) return rule + " (got '" + text + "')";
            return {};
        },
        "");
}

CLI::Validator number_from(double lo, double hi) {
    const std::string rule = "must be a number from " + bound(lo) + " to " + bound(hi);
    return CLI::Validator(
        [lo, hi, rule](std::string& text) -> std::string {
            double value = 0;
            if (!parse_number(text, value) || value < lo || value > hi)
                return rule + " (got '" + text + "')";
            return {};
        },
        "");
}

std::size_t choice_index(const std::string& value, const std::vector<std::string>& names) {
    const std::string wanted = lowercase(value);
    for (std::size_t i = 0; i < names.size(); ++i)
        if (lowercase(names[i]) == wanted) return i;
    return names.size();
}

std::string unknown_choice(const std::string& value, const std::vector<std::string>& names,
                           const std::string& what) {
    if (choice_index(value, names) < names.size()) return {};
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    const std::vector<std::string_view> views(names.begin(), names.end());
    const std::optional<std::string_view> near = nearest_key(lowercase(value), views);
    return "unknown " + what + " '" + value + "' (" +
           (near ? "did you mean '" + std::string(*near) + "'? " : std::string()) +
           "known: " + known + ")";
}

void add_verbosity_flags(CLI::App* sub, Verbosity& verbosity) {
    CLI::Option* quiet = sub->add_flag_callback(
        "-q,--quiet", [&verbosity] { verbosity = Verbosity::quiet; },
        "Print errors only (no progress, per-item lines, summary or warnings)");
    CLI::Option* verbose = sub->add_flag_callback(
        "-v,--verbose", [&verbosity] { verbosity = Verbosity::verbose; },
        "Also print what was loaded and how long each stage took");
    quiet->excludes(verbose);
    verbose->excludes(quiet);
}

} // namespace brougham::cli
