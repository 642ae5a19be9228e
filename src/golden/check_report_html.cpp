// The HTML report of a golden check (check_report.hpp): one page, images as data URIs.
#include "brougham/golden/check_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <sstream>

#include "brougham/core/atomic_file.hpp"
#include "brougham/core/version.hpp"
#include "brougham/image/image_io.hpp"
#include "golden/markup_escape.hpp"

namespace brougham {

namespace {

std::string number(double v, const char* format = "%.4g") {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

std::string base64(const std::string& bytes) {
    static constexpr char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t chunk = 0;
        for (std::size_t k = 0; k < 3; ++k)
            chunk = (chunk << 8) | (k < n ? std::uint8_t(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k)
            out += k <= n ? alphabet[(chunk >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

std::string verdict_class(Verdict v) {
    switch (v) {
    case Verdict::pass:
        return "pass";
    case Verdict::warning:
        return "warning";
    case Verdict::failure:
        return "failure";
    case Verdict::mismatch:
        return "mismatch";
    case Verdict::file_error:
        return "file-error";
    }
    return "failure";
}

std::string badge(Verdict v) {
    return "<span class=\"badge " + verdict_class(v) + "\">" + verdict_name(v) + "</span>";
}

constexpr const char* style = R"(
:root{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:#1d2330;background:#eef0f4}
body{margin:0}
header{background:#1d2330;color:#f4f6fa;padding:18px 28px 16px}
header h1{margin:0 0 6px;font-size:22px;font-weight:600}
header .meta{color:#aab3c5;font-size:13px;margin:4px 0 12px}
.counts span.badge{margin-right:6px;font-size:13px}
#filter{width:min(420px,90%);padding:7px 10px;border-radius:6px;border:1px solid #56607a;
  background:#2a3142;color:#fff;font-size:14px}
main{padding:18px 28px}
.scene{background:#fff;border-radius:8px;margin:0 0 16px;box-shadow:0 1px 3px #0002;
  border-left:6px solid #2e7d32}
.scene.failure,.scene.mismatch,.scene.file-error{border-left-color:#c62828}
.scene.warning{border-left-color:#d08700}
.scene>summary,.scene>h2{list-style:none;cursor:pointer;padding:12px 16px;margin:0;font-size:17px;font-weight:600}
.scene>summary::-webkit-details-marker{display:none}
.scene .path{color:#68718a;font-weight:400;font-size:13px;margin-left:8px}
.scene .line{color:#3b4356;font-weight:400;font-size:13px;display:block;margin-top:4px}
.comparison{padding:4px 16px 16px;border-top:1px solid #e3e6ec}
.reason{font-family:ui-monospace,monospace;font-size:13px;background:#fdecec;color:#8e1b1b;
  padding:8px 10px;border-radius:4px;white-space:pre-wrap}
.scene.warning .reason{background:#fff5e0;color:#6d4700}
.scene.pass .reason{background:#eaf5ea;color:#1f5a22}
.images{display:flex;flex-wrap:wrap;gap:12px;margin:10px 0}
figure{margin:0;flex:1 1 0;min-width:200px;max-width:660px}
figure img{width:100%;height:auto;display:block;border-radius:3px;background:#000;
  outline:1px solid #0003}
figure.flip img{cursor:crosshair}
figcaption{font-size:12px;color:#4a5266;margin-top:4px}
.missing{aspect-ratio:16/9;display:flex;align-items:center;justify-content:center;
  background:repeating-linear-gradient(45deg,#f6f6f8 0 10px,#eceef2 10px 20px);color:#8e1b1b;
  border-radius:3px;font-size:14px;outline:1px dashed #c62828}
table.stats{border-collapse:collapse;font-size:13px}
table.stats td{padding:2px 14px 2px 0;vertical-align:top}
table.stats td:first-child{color:#68718a}
.badge{display:inline-block;padding:2px 8px;border-radius:10px;font-size:12px;font-weight:700;
  color:#fff;background:#2e7d32;letter-spacing:.03em;margin-right:8px}
.badge.warning{background:#d08700}
.badge.failure,.badge.mismatch{background:#c62828}
.badge.file-error{background:#6a1b9a}
.orphans{background:#fff;border-radius:8px;padding:10px 16px;box-shadow:0 1px 3px #0002}
.orphans h2{font-size:16px;margin:4px 0}
.hidden{display:none}
)";

constexpr const char* script = R"(
document.getElementById('filter').addEventListener('input', function (e) {
  var q = e.target.value.toLowerCase();
  document.querySelectorAll('.scene').forEach(function (s) {
    s.classList.toggle('hidden', q !== '' && s.dataset.search.indexOf(q) < 0);
  });
});
document.querySelectorAll('.images').forEach(function (row) {
  var a = row.querySelector('img.new'), b = row.querySelector('img.golden');
  if (!a || !b) return;
  [[a, b], [b, a]].forEach(function (pair) {
    var img = pair[0], other = pair[1], cap = img.parentNode.querySelector('.which');
    var own = img.getAttribute('src'), label = cap ? cap.textContent : '';
    img.addEventListener('mouseenter', function () {
      img.src = other.getAttribute('src');
      if (cap) cap.textContent = other.dataset.label + ' (hovering)';
    });
    img.addEventListener('mouseleave', function () {
      img.src = own;
      if (cap) cap.textContent = label;
    });
  });
});
)";

std::string image_figure(const std::string& png, const std::string& role, const std::string& label,
                         const std::string& caption) {
    if (png.empty())
        return "<figure><div class=\"missing\">no " + markup_escaped(label) + "</div><figcaption>" +
               caption + "</figcaption></figure>";
    return "<figure class=\"" + std::string(role == "diff" ? "" : "flip") + "\"><img class=\"" +
           role + "\" data-label=\"" + label + "\" alt=\"" + label +
           "\" src=\"data:image/png;base64," + base64(png) + "\"><figcaption><b class=\"which\">" +
           label + "</b> " + caption + "</figcaption></figure>";
}

// "brougham 0.2.0 · tiled rasterizer · x86-64 SSE2", from a file's metadata (frame_render.hpp).
std::string provenance_text(const ImageMetadata& m) {
    const std::string software = metadata_value(m, "Software");
    if (software.empty()) return "not recorded";
    std::string text = software;
    if (const std::string r = metadata_value(m, "brougham:rasterizer"); !r.empty())
        text += " · " + r + " rasterizer";
    if (const std::string simd = metadata_value(m, "brougham:simd"); !simd.empty())
        text += " · " + simd;
    return text;
}

void write_stats(std::ostringstream& out, const GoldenComparison& g, const CompareThresholds& t,
                 bool custom) {
    const CompareResult& r = g.result;
    out << "<table class=\"stats\">";
    auto row = [&](const std::string& name, const std::string& value) {
        out << "<tr><td>" << name << "</td><td>" << value << "</td></tr>";
    };
    row("golden",
        markup_escaped(g.golden.string()) + (g.frame ? ", frame " + std::to_string(g.frame) : ""));
    if (r.width) row("size", std::to_string(r.width) + " × " + std::to_string(r.height));
    if (!g.missing && r.verdict != Verdict::file_error && r.verdict != Verdict::mismatch) {
        if (r.identical) {
            row("difference", "none: decoded pixels identical");
        } else {
            row("max error", number(r.max_error) + " at pixel (" + std::to_string(r.max_x) + ", " +
                                 std::to_string(r.max_y) + ") channel " +
                                 markup_escaped(r.max_channel));
            row("mean / RMS", number(r.mean_error) + " / " + number(r.rms_error));
            row("PSNR", number(r.psnr, "%.2f") + " dB");
        }
        row("failing pixels", std::to_string(r.failing_pixels) + " (" +
                                  number(r.failing_percent()) + " %; limit " +
                                  number(t.fail_percent) + " %)");
        row("warning pixels", std::to_string(r.warning_pixels));
    }
    row("tolerances",
        "fail " + number(t.fail) + ", warn " + number(t.warn) + ", hard_fail " +
            number(t.hard_fail) + ", fail_percent " + number(t.fail_percent) +
            (r.has_z ? ", Z " + number(t.z_tolerance) + " + " + number(t.z_relative) + "·|Z|"
                     : std::string()) +
            (custom ? " (from the scene's [test])" : " (defaults)"));
    if (r.has_z && !r.identical && !g.missing && r.verdict != Verdict::mismatch &&
        r.verdict != Verdict::file_error)
        row("Z", std::to_string(r.z_failing_pixels) + " pixels beyond tolerance, max " +
                     number(r.z_max_error) + " at (" + std::to_string(r.z_max_x) + ", " +
                     std::to_string(r.z_max_y) + ")");
    // Provenance: what made each file, so a difference between machines or versions shows.
    const std::string made_new = provenance_text(g.new_metadata);
    if (!g.missing) {
        const std::string made_golden = provenance_text(g.golden_metadata);
        row("golden made by",
            markup_escaped(made_golden) + (made_golden != made_new && made_golden != "not recorded"
                                               ? " <b>(not what made the new image)</b>"
                                               : ""));
        const std::string golden_hash = metadata_value(g.golden_metadata, "brougham:scene-hash"),
                          new_hash = metadata_value(g.new_metadata, "brougham:scene-hash");
        if (!golden_hash.empty() && golden_hash != new_hash)
            row("scene", "the golden was drawn from another version of the scene (scene hash " +
                             markup_escaped(golden_hash) + ", now " + markup_escaped(new_hash) +
                             ")");
    }
    row("new made by", markup_escaped(made_new));
    std::string files;
    for (const auto* f : {&g.new_file, &g.diff_file})
        if (!f->empty())
            files += (files.empty() ? "" : ", ") + markup_escaped(f->filename().string());
    if (!files.empty()) row("left for review", files);
    out << "</table>";
}

void write_scene(std::ostringstream& out, const SceneCheck& s) {
    const bool fold = s.verdict == Verdict::pass;
    const std::string search = s.name + " " + s.scene_file.string() + " " + verdict_name(s.verdict);
    std::string lower = search;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char ch) { return char(std::tolower(ch)); });
    out << "<details class=\"scene " << verdict_class(s.verdict) << "\" data-verdict=\""
        << verdict_name(s.verdict) << "\" data-severity=\"" << int(s.verdict) << "\" data-name=\""
        << markup_escaped(s.name) << "\" data-search=\"" << markup_escaped(lower) << "\""
        << (fold ? "" : " open") << "><summary>" << badge(s.verdict) << markup_escaped(s.name)
        << "<span class=\"path\">" << markup_escaped(s.scene_file.string()) << "</span>";
    if (fold && !s.comparisons.empty())
        out << "<span class=\"line\">"
            << markup_escaped(describe_comparison(s.comparisons.front(), s.thresholds))
            << "</span>";
    out << "</summary>";
    if (!s.error.empty())
        out << "<div class=\"comparison\"><p class=\"reason\">" << markup_escaped(s.error)
            << "</p></div>";
    for (const GoldenComparison& g : s.comparisons) {
        out << "<div class=\"comparison\"><p class=\"reason\">" << badge(g.result.verdict)
            << markup_escaped(describe_comparison(g, s.thresholds)) << "</p><div class=\"images\">"
            << image_figure(g.new_png, "new", "new",
                            g.golden_png.empty() ? "render" : "render · hover to see the golden")
            << image_figure(g.golden_png, "golden", "golden",
                            markup_escaped(g.golden.filename().string()) +
                                (g.golden_png.empty() ? "" : " · hover to see the new"))
            << image_figure(g.diff_png, "diff", "diff",
                            g.diff_png.empty()
                                ? std::string("nothing to compare")
                                : "heatmap: black where equal, bright at ≥ hard_fail (" +
                                      number(s.thresholds.hard_fail) + ")")
            << "</div>";
        write_stats(out, g, s.thresholds, s.custom_thresholds);
        out << "</div>";
    }
    for (const std::string& w : s.warnings)
        out << "<div class=\"comparison\"><p class=\"reason\">warning: " << markup_escaped(w)
            << "</p></div>";
    out << "</details>\n";
}

} // namespace

std::string describe_comparison(const GoldenComparison& g, const CompareThresholds& t) {
    const CompareResult& r = g.result;
    const std::string golden = g.golden.string();
    if (g.written) return (g.missing ? "created " : "updated ") + golden;
    if (g.missing) return "no golden: " + golden + " (brougham check --update creates it)";
    if (r.verdict == Verdict::file_error || r.verdict == Verdict::mismatch) return r.reason;
    if (r.identical) return "identical to " + golden;
    return golden + ": " + std::to_string(r.failing_pixels) + " pixels fail (" +
           number(r.failing_percent()) + " %, limit " + number(t.fail_percent) + " %), " +
           std::to_string(r.warning_pixels) + " warn, max " + number(r.max_error) + " at (" +
           std::to_string(r.max_x) + ", " + std::to_string(r.max_y) + ") " + r.max_channel +
           (r.max_error > t.hard_fail ? " > hard_fail " + number(t.hard_fail) : "") + ", PSNR " +
           number(r.psnr, "%.2f") + " dB" +
           (r.has_z && r.z_max_error > 0
                ? "; Z: " + std::to_string(r.z_failing_pixels) + " beyond " +
                      number(t.z_tolerance) + " + " + number(t.z_relative) + "·|Z|, max " +
                      number(r.z_max_error) + " at (" + std::to_string(r.z_max_x) + ", " +
                      std::to_string(r.z_max_y) + ")"
                : "");
}

std::vector<const SceneCheck*> scenes_worst_first(const GoldenCheckRun& run) {
    std::vector<const SceneCheck*> order;
    for (const SceneCheck& s : run.scenes) order.push_back(&s);
    std::stable_sort(order.begin(), order.end(), [](const SceneCheck* a, const SceneCheck* b) {
        return int(a->verdict) > int(b->verdict);
    });
    return order;
}

std::string check_report_html(const GoldenCheckRun& run, const ReportContext& context) {
    int counts[5] = {};
    for (const SceneCheck& s : run.scenes) ++counts[int(s.verdict)];
    std::string title = "brougham check: ";
    const int bad = counts[2] + counts[3] + counts[4];
    // A scene checked at several frames counts once per frame: "cases" then.
    const std::string unit = run.scene_count() == run.scenes.size() ? " scenes" : " cases";
    title += bad ? std::to_string(bad) + " failing of " + std::to_string(run.scenes.size()) + unit
                 : "all " + std::to_string(run.scenes.size()) + unit + " pass";

    std::ostringstream out;
    out << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        << "<meta name=\"viewport\" content=\"width=device-width,initial-scale=1\"><title>"
        << markup_escaped(title) << "</title><style>" << style
        << "</style></head><body>\n<header><h1>" << markup_escaped(title)
        << "</h1><div class=\"counts\">";
    for (Verdict v : {Verdict::file_error, Verdict::mismatch, Verdict::failure, Verdict::warning,
                      Verdict::pass})
        if (counts[int(v)])
            out << "<span class=\"badge " << verdict_class(v) << "\">" << counts[int(v)] << " "
                << verdict_name(v) << "</span>";
    if (!run.orphans.empty())
        out << "<span class=\"badge warning\">" << run.orphans.size() << " ORPHAN</span>";
    out << "</div><p class=\"meta\">golden folder " << markup_escaped(context.golden_dir.string())
        << " · brougham " << version << " · threads "
        << (context.threads ? std::to_string(context.threads) : std::string("all"))
        << (context.update ? " · --update" : "")
        << "</p><input id=\"filter\" type=\"search\" placeholder=\"Filter scenes by name, path or "
           "verdict…\" aria-label=\"filter\"></header>\n<main>\n";
    for (const SceneCheck* s : scenes_worst_first(run)) write_scene(out, *s);
    if (!run.orphans.empty()) {
        out << "<section class=\"orphans\"><h2>Orphan goldens (no checked scene or frame uses "
               "them)</h2><ul>";
        for (const auto& o : run.orphans) out << "<li>" << markup_escaped(o.string()) << "</li>";
        out << "</ul></section>\n";
    }
    out << "</main><script>" << script << "</script></body></html>\n";
    return out.str();
}

std::filesystem::path write_check_report(const GoldenCheckRun& run, const ReportContext& context,
                                         const std::filesystem::path& report_dir) {
    const std::string html = check_report_html(run, context);
    const std::string junit = check_report_junit(run);
    const auto page = report_dir / "index.html";
    write_file_atomically(page, std::as_bytes(std::span(html.data(), html.size())));
    write_file_atomically(report_dir / "junit.xml",
                          std::as_bytes(std::span(junit.data(), junit.size())));
    return page;
}

} // namespace brougham
