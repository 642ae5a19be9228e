// CompareResult as JSON, for `compare --json` and the `check` report (image_compare.hpp).
#include <cmath>
#include <cstdio>
#include <string>

#include "brougham/golden/image_compare.hpp"

namespace brougham {

namespace {

std::string json_number(double v) {
    if (!std::isfinite(v)) return "null";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", v);
    return buffer;
}

std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out += buffer;
        } else {
            out += ch;
        }
    }
    return out + '"';
}

} // namespace

std::string to_json(const CompareResult& r, const CompareThresholds& t) {
    std::string channels;
    for (const std::string& c : r.channels)
        channels += (channels.empty() ? "" : ", ") + json_string(c);
    std::string j = "{";
    j += "\"verdict\": " + json_string(verdict_name(r.verdict));
    j += ", \"exit_code\": " + std::to_string(int(r.verdict));
    if (!r.reason.empty()) j += ", \"reason\": " + json_string(r.reason);
    if (r.verdict != Verdict::file_error) {
        j +=
            ", \"width\": " + std::to_string(r.width) + ", \"height\": " + std::to_string(r.height);
        j += ", \"channels\": [" + channels + "]";
    }
    if (r.verdict != Verdict::file_error && r.verdict != Verdict::mismatch) {
        j += ", \"identical\": " + std::string(r.identical ? "true" : "false");
        j += ", \"mean_error\": " + json_number(r.mean_error);
        j += ", \"rms_error\": " + json_number(r.rms_error);
        j += ", \"psnr_db\": " + json_number(r.psnr);
        j += ", \"max_error\": " + json_number(r.max_error);
        j += ", \"max_pixel\": [" + std::to_string(r.max_x) + ", " + std::to_string(r.max_y) + "]";
        j += ", \"max_channel\": " + json_string(r.max_channel);
        j += ", \"failing_pixels\": " + std::to_string(r.failing_pixels);
        j += ", \"failing_percent\": " + json_number(r.failing_percent());
        j += ", \"warning_pixels\": " + std::to_string(r.warning_pixels);
        j += ", \"pixels\": " + std::to_string(r.pixel_count());
    }
    j += ", \"thresholds\": {\"fail\": " + json_number(t.fail) +
         ", \"fail_percent\": " + json_number(t.fail_percent) +
         ", \"hard_fail\": " + json_number(t.hard_fail) + ", \"warn\": " + json_number(t.warn) +
         "}";
    return j + "}";
}

} // namespace brougham
