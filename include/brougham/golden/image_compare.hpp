#pragma once
// Golden-image comparison: the decision table of `brougham compare` and `check` (docs/design.md
// §5, docs/golden-images.md).
//
// Values are compared as the files decode them (8-bit codes as code/255, floats as they are),
// per channel, per pixel:
//   sizes or channel sets differ                                     → 3 MISMATCH
//   a file cannot be read                                            → 4 FILE ERROR
//   every value identical                                            → 0 PASS
//   a pixel *fails* when any channel differs by more than `fail`, and *warns* when its largest
//   difference is above `warn` but not above `fail`;
//   failing pixels > fail_percent % of all pixels, or any difference > hard_fail → 2 FAILURE
//   else some pixel fails or warns                                   → 1 WARNING
//   else (every difference ≤ warn)                                   → 0 PASS
// Non-finite values: the same infinity on both sides, or NaN on both sides, is equal (a NaN
// reproduced at the same place is the same decoded content; whether it belongs in a golden is
// the renderer's business, not the comparison's). Any other pairing involving a non-finite
// value is an infinite difference: that pixel fails and the verdict is FAILURE.
// Channel sets are compared by name; the same names in another order are matched by name.
//
// Tolerances are per channel: every channel but Z (R, G, B, A, AOVs) by the tiers above; a
// channel named "Z" (planar depth, in world units, of an EXR golden) by its own tolerance,
// because a depth difference is not a colour difference: a Z value fails when
//   |new − reference| > z_tolerance + z_relative · |reference|,
// and then its pixel fails (one pixel counted once, whichever channels fail). Infinities (the
// background's +inf) must match exactly: an unmatched non-finite Z is an infinite difference
// and a FAILURE. Z has no warning tier and no part in the colour statistics (mean, RMS, PSNR,
// max error, hard_fail); its own figures are z_max_error and z_failing_pixels.

#include <cstddef>
#include <filesystem>
#include <string>

#include "brougham/image/image_io.hpp"

namespace brougham {

struct CompareThresholds {
    double fail = 0.004;        // a channel difference above this makes the pixel fail
    double fail_percent = 0.02; // FAILURE when more than this % of pixels fail
    double hard_fail = 0.012;   // FAILURE when any channel difference is above this
    double warn = 0.002;        // a channel difference above this makes the pixel warn
    double z_tolerance = 1e-4;  // Z: absolute tolerance, world units
    double z_relative = 1e-4;   // Z: plus this fraction of |reference Z|
};

// The verdict is the exit code of `compare`.
enum class Verdict : int { pass = 0, warning = 1, failure = 2, mismatch = 3, file_error = 4 };

// "PASS", "WARNING", "FAILURE", "MISMATCH", "FILE ERROR".
const char* verdict_name(Verdict verdict);

struct CompareResult {
    Verdict verdict = Verdict::pass;
    std::string reason; // why, for MISMATCH and FILE ERROR ("<file>: <what>"); else empty

    int width = 0, height = 0;
    std::vector<std::string> channels; // of the new image, in its order
    bool identical = false;            // every value equal (see non-finite rule above)

    // Over all channels of all pixels; infinite when some non-finite value is unmatched.
    double mean_error = 0;
    double rms_error = 0;
    double psnr = 0; // dB, 20·log10(peak / rms) with peak = max(1, largest value); +inf if equal
    double max_error = 0;
    int max_x = 0, max_y = 0;       // the pixel of max_error (row 0 at the top)
    std::string max_channel;        // and its channel's name
    std::size_t failing_pixels = 0; // some channel differs by more than `fail` (or Z fails)
    std::size_t warning_pixels = 0; // largest difference in (warn, fail], and Z passes

    // The Z channel (see above), when the images have one.
    bool has_z = false;
    double z_max_error = 0; // largest |new − reference| of Z; infinite when unmatched
    int z_max_x = 0, z_max_y = 0;
    std::size_t z_failing_pixels = 0; // Z beyond its tolerance

    std::size_t pixel_count() const { return std::size_t(width) * std::size_t(height); }
    double failing_percent() const {
        return pixel_count() == 0 ? 0.0 : 100.0 * double(failing_pixels) / double(pixel_count());
    }
};

// Compares two decoded images (new first, reference second). Thresholds must be ≥ 0
// (std::invalid_argument otherwise). Never returns file_error.
CompareResult compare_images(const FloatImage& new_image, const FloatImage& reference,
                             const CompareThresholds& thresholds = {});

// Reads and compares two files; a file that cannot be read gives verdict file_error with
// reason "<file>: <what>" (the first such file, new before reference).
CompareResult compare_files(const std::filesystem::path& new_path,
                            const std::filesystem::path& reference_path,
                            const CompareThresholds& thresholds = {});

// The result as one JSON object on one line (non-finite numbers as null), for `compare --json`.
std::string to_json(const CompareResult& result, const CompareThresholds& thresholds);

struct HeatmapOptions {
    double full_scale = 0.012;         // a difference of this much or more maps to the top colour
    std::string color_map = "inferno"; // any OpenImageIO colour map name
    // Z (see above) is drawn on its own scale: three times its tolerance maps to the top colour,
    // as hard_fail is three times fail by default.
    double z_tolerance = 1e-4, z_relative = 1e-4;
};

// A display-referred RGB picture of where and how much two same-sized, same-channel images
// differ: per pixel the largest channel difference d (equal non-finite values count as 0,
// unmatched ones as full scale), mapped through the colour map at min(d / full_scale, 1) (Z
// at min(|dz| / (3 · its tolerance), 1)).
// Pixels with d == 0 are exactly black, every other pixel is not (every map colour has a
// channel ≥ 1/255 once quantized, and black is reserved). Throws Error when the images cannot
// be compared (size or channels).
FloatImage make_heatmap(const FloatImage& new_image, const FloatImage& reference,
                        const HeatmapOptions& options = {});

// make_heatmap written to `path` (write_float_image: a .png holds the colours as raw 8-bit).
void write_heatmap(const FloatImage& new_image, const FloatImage& reference,
                   const std::filesystem::path& path, const HeatmapOptions& options = {});

} // namespace brougham
