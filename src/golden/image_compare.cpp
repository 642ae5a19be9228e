// The decision table of image_compare.hpp, on top of OpenImageIO's ImageBufAlgo::compare.
//
// OIIO computes the statistics (mean, RMS, PSNR, max and its place, warn/fail pixel counts);
// the decision is ours, because OIIO 2.4's idiff returns 2 for a size mismatch and never warns
// when no pixel fails. Non-finite values are settled here before OIIO sees them: its compare
// counts the first unmatched non-finite value as the max error without counting it as a
// failure, and inf − inf would poison its sums.
#include "brougham/golden/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "brougham/core/diagnostics.hpp"
#include "image/oiio_plugin.hpp"

namespace brougham {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

bool same_value(float a, float b) {
    return a == b || (std::isnan(a) && std::isnan(b));
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
    return s.empty() ? "(none)" : s;
}

// Where each channel of `new_image` lives in `reference`, or a reason they cannot be compared.
std::string match_channels(const FloatImage& new_image, const FloatImage& reference,
                           std::vector<std::size_t>& reference_channel) {
    if (new_image.width != reference.width || new_image.height != reference.height)
        return "sizes differ: new is " + std::to_string(new_image.width) + "x" +
               std::to_string(new_image.height) + ", reference is " +
               std::to_string(reference.width) + "x" + std::to_string(reference.height);
    std::vector<std::string> a = new_image.channels, b = reference.channels;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b)
        return "channels differ: new has " + joined(new_image.channels) + ", reference has " +
               joined(reference.channels);
    reference_channel.clear();
    for (const std::string& name : new_image.channels)
        reference_channel.push_back(std::size_t(reference.find_channel(name)));
    return {};
}

void check_thresholds(const CompareThresholds& t) {
    for (double v : {t.fail, t.fail_percent, t.hard_fail, t.warn, t.z_tolerance, t.z_relative})
        if (!(v >= 0)) throw std::invalid_argument("compare thresholds must be >= 0");
}

} // namespace

const char* verdict_name(Verdict verdict) {
    switch (verdict) {
    case Verdict::pass:
        return "PASS";
    case Verdict::warning:
        return "WARNING";
    case Verdict::failure:
        return "FAILURE";
    case Verdict::mismatch:
        return "MISMATCH";
    case Verdict::file_error:
        return "FILE ERROR";
    }
    return "?";
}

CompareResult compare_images(const FloatImage& new_image, const FloatImage& reference,
                             const CompareThresholds& thresholds) {
    check_thresholds(thresholds);
    CompareResult result;
    result.width = new_image.width;
    result.height = new_image.height;
    result.channels = new_image.channels;
    std::vector<std::size_t> ref_channel;
    result.reason = match_channels(new_image, reference, ref_channel);
    if (!result.reason.empty()) {
        result.verdict = Verdict::mismatch;
        return result;
    }

    // The colour channels go to OIIO (every channel but Z); Z is settled here (see the header).
    const std::size_t n = new_image.pixel_count(), nch = new_image.channel_count();
    const int z = new_image.find_channel("Z");
    result.has_z = z >= 0;
    std::vector<std::size_t> colour; // channel indices of new_image
    for (std::size_t c = 0; c < nch; ++c)
        if (int(c) != z) colour.push_back(c);
    const std::size_t ncol = colour.size();

    // Settle non-finite values, pixel by pixel: equal ones become 0 on both sides; a pixel
    // with an unmatched one is taken out of OIIO's view (zeroed on both sides) and counted
    // here as failing with an infinite error.
    std::vector<float> a(n * ncol), b(n * ncol);
    std::vector<bool> z_fails(result.has_z ? n : 0), colour_unmatched(result.has_z ? n : 0);
    bool identical = true;
    std::size_t unmatched_pixels = 0;
    for (std::size_t p = 0; p < n; ++p) {
        bool unmatched = false;
        std::size_t unmatched_channel = 0;
        for (std::size_t k = 0; k < ncol; ++k) {
            const std::size_t c = colour[k];
            const float va = new_image.values[p * nch + c];
            const float vb = reference.values[p * reference.channel_count() + ref_channel[c]];
            const bool same = same_value(va, vb);
            identical = identical && same;
            const bool finite = std::isfinite(va) && std::isfinite(vb);
            a[p * ncol + k] = same && !finite ? 0.0f : va;
            b[p * ncol + k] = same && !finite ? 0.0f : vb;
            if (!same && !finite && !unmatched) {
                unmatched = true;
                unmatched_channel = c;
            }
        }
        if (result.has_z) {
            const float za = new_image.values[p * nch + std::size_t(z)];
            const float zb =
                reference.values[p * reference.channel_count() + ref_channel[std::size_t(z)]];
            if (!same_value(za, zb)) {
                identical = false;
                const double d = std::isfinite(za) && std::isfinite(zb)
                                     ? std::abs(double(za) - double(zb))
                                     : infinity;
                if (std::isinf(d) ||
                    d > thresholds.z_tolerance + thresholds.z_relative * std::abs(double(zb))) {
                    z_fails[p] = true;
                    ++result.z_failing_pixels;
                }
                if (d > result.z_max_error) {
                    result.z_max_error = d;
                    result.z_max_x = int(p % std::size_t(new_image.width));
                    result.z_max_y = int(p / std::size_t(new_image.width));
                }
            }
            colour_unmatched[p] = unmatched;
        }
        if (!unmatched) continue;
        std::fill_n(a.begin() + std::ptrdiff_t(p * ncol), ncol, 0.0f);
        std::fill_n(b.begin() + std::ptrdiff_t(p * ncol), ncol, 0.0f);
        if (unmatched_pixels++ == 0) {
            result.max_x = int(p % std::size_t(new_image.width));
            result.max_y = int(p / std::size_t(new_image.width));
            result.max_channel = new_image.channels[unmatched_channel];
        }
    }
    result.identical = identical;
    if (identical) {
        result.verdict = Verdict::pass;
        result.psnr = infinity;
        return result;
    }

    oiio_plugin::CompareStats stats;
    if (ncol > 0)
        stats = oiio_plugin::functions().compare(a.data(), b.data(), new_image.width,
                                                 new_image.height, int(ncol),
                                                 float(thresholds.fail), float(thresholds.warn));
    if (unmatched_pixels > 0) {
        result.mean_error = result.rms_error = result.max_error = infinity;
        result.psnr = -infinity;
    } else if (ncol > 0) {
        result.mean_error = stats.mean_error;
        result.rms_error = stats.rms_error;
        result.psnr = stats.psnr;
        result.max_error = stats.max_error;
        result.max_x = stats.max_x;
        result.max_y = stats.max_y;
        result.max_channel = new_image.channels[colour[std::size_t(stats.max_channel)]];
    }
    // OIIO's nwarn counts every pixel above `warn`, failing ones included.
    result.failing_pixels = stats.failing + unmatched_pixels;
    result.warning_pixels = stats.warning > stats.failing ? stats.warning - stats.failing : 0;
    bool any_warning = stats.warning > 0;
    if (result.z_failing_pixels > 0) {
        // A pixel whose Z fails fails once: add those whose colour does not fail already, and
        // take out of the warning count those whose colour only warns.
        for (std::size_t p = 0; p < n; ++p) {
            if (!z_fails[p]) continue;
            float largest = 0;
            for (std::size_t k = 0; k < ncol; ++k)
                largest = std::max(largest, std::abs(a[p * ncol + k] - b[p * ncol + k]));
            if (colour_unmatched[p] || largest > float(thresholds.fail)) continue;
            ++result.failing_pixels;
            if (largest > float(thresholds.warn) && result.warning_pixels > 0)
                --result.warning_pixels;
        }
        any_warning = true;
    }

    const double failing_limit = thresholds.fail_percent / 100.0 * double(n);
    if (double(result.failing_pixels) > failing_limit || result.max_error > thresholds.hard_fail ||
        std::isinf(result.z_max_error))
        result.verdict = Verdict::failure;
    else if (result.failing_pixels > 0 || any_warning)
        result.verdict = Verdict::warning;
    else
        result.verdict = Verdict::pass;
    return result;
}

CompareResult compare_files(const std::filesystem::path& new_path,
                            const std::filesystem::path& reference_path,
                            const CompareThresholds& thresholds) {
    check_thresholds(thresholds);
    FloatImage images[2];
    const std::filesystem::path* paths[2] = {&new_path, &reference_path};
    for (int i = 0; i < 2; ++i) {
        try {
            images[i] = read_image(*paths[i]);
        } catch (const Error& e) {
            CompareResult result;
            result.verdict = Verdict::file_error;
            result.reason = e.what();
            return result;
        }
    }
    return compare_images(images[0], images[1], thresholds);
}

FloatImage make_heatmap(const FloatImage& new_image, const FloatImage& reference,
                        const HeatmapOptions& options) {
    std::vector<std::size_t> ref_channel;
    const std::string why = match_channels(new_image, reference, ref_channel);
    if (!why.empty()) throw Error("cannot draw a difference heatmap: " + why);

    // Largest channel difference per pixel, then its place on the colour map.
    const std::size_t n = new_image.pixel_count(), nch = new_image.channel_count();
    const int z = new_image.find_channel("Z");
    std::vector<double> difference(n, 0.0); // 0 exactly where the pixel is equal
    std::vector<float> position(n);
    for (std::size_t p = 0; p < n; ++p) {
        double t = 0; // the pixel's place on the map before clamping
        for (std::size_t c = 0; c < nch; ++c) {
            const float va = new_image.values[p * nch + c];
            const float vb = reference.values[p * reference.channel_count() + ref_channel[c]];
            if (same_value(va, vb)) continue;
            const double d = std::isfinite(va) && std::isfinite(vb)
                                 ? std::abs(double(va) - double(vb))
                                 : infinity;
            difference[p] = std::max(difference[p], d);
            const double scale =
                int(c) == z ? 3 * (options.z_tolerance + options.z_relative * std::abs(double(vb)))
                            : options.full_scale;
            t = std::max(t, scale > 0 ? d / scale : 1.0);
        }
        position[p] = float(std::min(t, 1.0));
    }

    FloatImage heatmap;
    heatmap.width = new_image.width;
    heatmap.height = new_image.height;
    heatmap.channels = {"R", "G", "B"};
    heatmap.values.resize(n * 3);
    std::string reason;
    if (!oiio_plugin::functions().color_map(position.data(), new_image.width, new_image.height,
                                            options.color_map, heatmap.values.data(), reason))
        throw Error("cannot draw a difference heatmap with colour map '" + options.color_map +
                    "': " + reason);
    // Black means "equal" and nothing else: clear equal pixels, and lift a differing pixel
    // whose colour would quantize to black (maps that start at black) to the first grey.
    for (std::size_t p = 0; p < n; ++p) {
        float* rgb = &heatmap.values[p * 3];
        if (difference[p] == 0) {
            std::fill_n(rgb, 3, 0.0f);
        } else if (std::max({rgb[0], rgb[1], rgb[2]}) < 1.0f / 255.0f) {
            std::fill_n(rgb, 3, 1.0f / 255.0f);
        }
    }
    return heatmap;
}

void write_heatmap(const FloatImage& new_image, const FloatImage& reference,
                   const std::filesystem::path& path, const HeatmapOptions& options) {
    FloatImage heatmap;
    try {
        heatmap = make_heatmap(new_image, reference, options);
    } catch (const Error& e) {
        throw Error(FileLoc{path.string()}, e.message());
    }
    write_float_image(heatmap, path);
}

} // namespace brougham
