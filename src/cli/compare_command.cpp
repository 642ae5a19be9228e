// `brougham compare NEW REF`: the golden-image decision table on two files (exit code = verdict).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "brougham/core/allocation_budget.hpp"
#include "brougham/core/diagnostics.hpp"
#include "brougham/core/file_ledger.hpp"
#include "brougham/golden/golden_folder.hpp"
#include "brougham/golden/image_compare.hpp"
#include "brougham/image/image_io.hpp"
#include "cli/command.hpp"
#include "cli/console.hpp"
#include "cli/option_checks.hpp"
#include "cli/render_options.hpp"

namespace brougham::cli {

namespace {

struct CompareOptions {
    std::filesystem::path new_path;
    std::filesystem::path reference_path;
    CompareThresholds thresholds;
    std::filesystem::path diff_path;
    bool json = false;
    Verbosity verbosity = Verbosity::normal;
    std::uint64_t memory_limit = 0; // 0: default_memory_limit()
};

constexpr const char* decision_table = R"(Decision table (exit code: verdict):
  3 MISMATCH    sizes or channel sets differ
  4 FILE ERROR  a file cannot be read (or --diff cannot be written)
  0 PASS        every decoded value identical, or every difference <= --warn
  A pixel FAILS when any channel differs by more than --fail, and WARNS when its
  largest difference is above --warn but not above --fail.
  2 FAILURE     failing pixels > --fail-percent % of the image, or any channel
                differs by more than --hard-fail
  1 WARNING     some pixel fails or warns, within those limits
Values compare as the files decode them (8-bit as code/255). The same infinity,
or NaN, on both sides is equal; any other non-finite difference is a FAILURE.
A channel named Z (an EXR's depth) has its own tolerance instead: its pixel fails
when |new - ref| > --z-tolerance + --z-relative * |ref|; Z is not in the colour
statistics and has no warning tier.
--diff writes a heatmap: black where equal, inferno up to --hard-fail.
The report goes to stdout (-q: none; --json: one JSON object instead); one summary
line goes to stderr, and so does an error (MISMATCH, FILE ERROR).)";

std::string number(double v, const char* format = "%.6g") {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

void print_text(const CompareOptions& o, const CompareResult& r) {
    std::string channels;
    for (const std::string& c : r.channels) channels += (channels.empty() ? "" : ",") + c;
    std::cout << "new:            " << o.new_path.string() << '\n'
              << "reference:      " << o.reference_path.string() << '\n'
              << "size:           " << r.width << "x" << r.height << ", channels " << channels
              << '\n';
    if (r.identical) {
        std::cout << "identical:      yes\n";
    } else {
        std::cout << "mean error:     " << number(r.mean_error) << '\n'
                  << "RMS error:      " << number(r.rms_error) << '\n'
                  << "max error:      " << number(r.max_error) << " at pixel (" << r.max_x << ", "
                  << r.max_y << ") channel " << r.max_channel << '\n'
                  << "PSNR:           " << number(r.psnr, "%.2f") << " dB\n";
    }
    if (r.has_z) {
        std::cout << "Z max error:    " << number(r.z_max_error);
        if (r.z_max_error > 0) std::cout << " at pixel (" << r.z_max_x << ", " << r.z_max_y << ")";
        std::cout << "; " << r.z_failing_pixels << " pixels beyond "
                  << number(o.thresholds.z_tolerance) << " + " << number(o.thresholds.z_relative)
                  << " * |Z|\n";
    }
    std::cout << "failing pixels: " << r.failing_pixels << " ("
              << number(r.failing_percent(), "%.4g") << " %, limit "
              << number(o.thresholds.fail_percent) << " %; above " << number(o.thresholds.fail)
              << ")\n"
              << "warning pixels: " << r.warning_pixels << " (above " << number(o.thresholds.warn)
              << ")\n"
              << "verdict:        " << verdict_name(r.verdict) << " (exit " << int(r.verdict)
              << ")\n";
}

// "compare: WARNING (exit 1): 0 failing pixels, 12288 warning pixels, max error 0.0039".
std::string summary(const CompareResult& r) {
    std::string text = std::string("compare: ") + verdict_name(r.verdict) + " (exit " +
                       std::to_string(int(r.verdict)) + "): ";
    if (r.identical) return text + "identical";
    return text + std::to_string(r.failing_pixels) + " failing pixel" +
           (r.failing_pixels == 1 ? "" : "s") + ", " + std::to_string(r.warning_pixels) +
           " warning pixel" + (r.warning_pixels == 1 ? "" : "s") + ", max error " +
           number(r.max_error) + " at (" + std::to_string(r.max_x) + ", " +
           std::to_string(r.max_y) + ") " + r.max_channel;
}

std::string describe_image(const std::filesystem::path& path, const FloatImage& image) {
    std::string channels;
    for (const std::string& c : image.channels) channels += (channels.empty() ? "" : ",") + c;
    return "read " + path.string() + ": " + std::to_string(image.width) + "x" +
           std::to_string(image.height) + ", channels " + channels;
}

int run_compare(const CompareOptions& o) {
    Console console(o.verbosity);
    CompareResult result;
    FloatImage new_image, reference;
    // Both inputs read as every input is (regular files, bounded by the budget) and recorded,
    // so that --diff can never name one of them.
    FileLedger ledger;
    AllocationBudget budget(o.memory_limit ? o.memory_limit : default_memory_limit());
    Diagnostics guards;
    guards.set_guards(&ledger, &budget);
    try {
        new_image = read_image(o.new_path, guards);
        budget.reserve(new_image.values.size() * sizeof(float), FileLoc{o.new_path.string()},
                       "the image");
        console.detail(describe_image(o.new_path, new_image));
        reference = read_image(o.reference_path, guards);
        budget.reserve(reference.values.size() * sizeof(float), FileLoc{o.reference_path.string()},
                       "the image");
        console.detail(describe_image(o.reference_path, reference));
        result = compare_images(new_image, reference, o.thresholds);
    } catch (const Error& e) {
        result.verdict = Verdict::file_error;
        result.reason = e.what();
    }
    if (result.verdict == Verdict::mismatch)
        result.reason = o.new_path.string() + ": cannot compare with " + o.reference_path.string() +
                        ": " + result.reason;

    if (!o.diff_path.empty() && result.verdict != Verdict::file_error &&
        result.verdict != Verdict::mismatch) {
        try {
            const std::string prefix = "--diff " + o.diff_path.string();
            ledger.check_output(o.diff_path, prefix);
            if (const auto golden = golden_folder_containing(o.diff_path))
                throw Error(prefix + ": refusing to write into the golden-image folder '" +
                            golden->string() + "'");
            HeatmapOptions heatmap;
            if (o.thresholds.hard_fail > 0) heatmap.full_scale = o.thresholds.hard_fail;
            heatmap.z_tolerance = o.thresholds.z_tolerance;
            heatmap.z_relative = o.thresholds.z_relative;
            write_heatmap(new_image, reference, o.diff_path, heatmap);
        } catch (const Error& e) {
            result.verdict = Verdict::file_error;
            result.reason = e.what();
        }
    }

    const bool compared =
        result.verdict != Verdict::file_error && result.verdict != Verdict::mismatch;
    if (o.json)
        std::cout << to_json(result, o.thresholds) << std::endl;
    else if (compared && !console.quiet())
        print_text(o, result);
    if (!result.reason.empty())
        console.error(result.reason);
    else
        console.line(summary(result));
    return int(result.verdict);
}

} // namespace

Subcommand add_compare_command(CLI::App& app) {
    auto options = std::make_shared<CompareOptions>();
    CLI::App* sub = app.add_subcommand(
        "compare", "Compare a new image with a reference (golden) image; the exit code is the "
                   "verdict");
    sub->add_option("NEW", options->new_path, "The new image (any format OpenImageIO reads)")
        ->required();
    sub->add_option("REF", options->reference_path, "The reference image")->required();
    sub->add_option("--fail", options->thresholds.fail,
                    "A pixel fails when a channel differs by more than this")
        ->type_name("T")
        ->check(number_at_least(0))
        ->capture_default_str();
    sub->add_option("--fail-percent", options->thresholds.fail_percent,
                    "FAILURE when more than this percentage of pixels fail (0 to 100)")
        ->type_name("P")
        ->check(number_from(0, 100))
        ->capture_default_str();
    sub->add_option("--hard-fail", options->thresholds.hard_fail,
                    "FAILURE when any channel differs by more than this")
        ->type_name("H")
        ->check(number_at_least(0))
        ->capture_default_str();
    sub->add_option("--warn", options->thresholds.warn,
                    "A pixel warns when a channel differs by more than this")
        ->type_name("T")
        ->check(number_at_least(0))
        ->capture_default_str();
    sub->add_option("--z-tolerance", options->thresholds.z_tolerance,
                    "Z (depth) fails beyond this absolute difference, world units")
        ->type_name("T")
        ->check(number_at_least(0))
        ->capture_default_str();
    sub->add_option("--z-relative", options->thresholds.z_relative,
                    "plus this fraction of the reference's |Z|")
        ->type_name("R")
        ->check(number_at_least(0))
        ->capture_default_str();
    sub->add_option("--diff", options->diff_path,
                    "Write a difference heatmap here (.png, .exr, ...; written atomically)")
        ->type_name("FILE");
    sub->add_flag("--json", options->json, "Print the result as one JSON object");
    add_verbosity_flags(sub, options->verbosity);
    add_memory_limit_option(sub, options->memory_limit);
    sub->footer(decision_table);
    return {sub, [options] { return run_compare(*options); }};
}

} // namespace brougham::cli
