// CompareResult as JSON, for `compare --json` (image_compare.hpp).
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "brougham/golden/image_compare.hpp"

namespace brougham {

namespace {

// JSON has no infinity or NaN: a non-finite figure (the PSNR of identical images) is null.
nlohmann::ordered_json number_or_null(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

} // namespace

std::string to_json(const CompareResult& r, const CompareThresholds& t) {
    nlohmann::ordered_json j;
    j["verdict"] = verdict_name(r.verdict);
    j["exit_code"] = int(r.verdict);
    if (!r.reason.empty()) j["reason"] = r.reason;
    if (r.verdict != Verdict::file_error) {
        j["width"] = r.width;
        j["height"] = r.height;
        j["channels"] = r.channels;
    }
    if (r.verdict != Verdict::file_error && r.verdict != Verdict::mismatch) {
        j["identical"] = r.identical;
        j["mean_error"] = number_or_null(r.mean_error);
        j["rms_error"] = number_or_null(r.rms_error);
        j["psnr_db"] = number_or_null(r.psnr);
        j["max_error"] = number_or_null(r.max_error);
        j["max_pixel"] = {r.max_x, r.max_y};
        j["max_channel"] = r.max_channel;
        j["failing_pixels"] = r.failing_pixels;
        j["failing_percent"] = number_or_null(r.failing_percent());
        j["warning_pixels"] = r.warning_pixels;
        j["pixels"] = r.pixel_count();
        if (r.has_z) { // an image with a Z channel: its own figures (image_compare.hpp)
            j["z_max_error"] = number_or_null(r.z_max_error);
            j["z_max_pixel"] = {r.z_max_x, r.z_max_y};
            j["z_failing_pixels"] = r.z_failing_pixels;
        }
    }
    j["thresholds"] = {{"fail", number_or_null(t.fail)},
                       {"fail_percent", number_or_null(t.fail_percent)},
                       {"hard_fail", number_or_null(t.hard_fail)},
                       {"warn", number_or_null(t.warn)}};
    if (r.has_z) {
        j["thresholds"]["z_tolerance"] = number_or_null(t.z_tolerance);
        j["thresholds"]["z_relative"] = number_or_null(t.z_relative);
    }
    // Invalid UTF-8 in a path (a reason) is replaced, never thrown.
    return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

} // namespace brougham
