#pragma once
// The report of a golden check (golden_check.hpp): one self-contained HTML page for people and
// JUnit XML for CI servers (docs/design.md §5).
//
// The HTML page (`index.html`) needs nothing but itself: every image is embedded as a base64
// PNG data URI, styles and the small script are inline, nothing is fetched. Scenes appear
// worst first (FILE ERROR, MISMATCH, FAILURE, then WARNING, then PASS; in the given order
// within a verdict). Each comparison shows new | golden | diff heatmap with its statistics;
// hovering the new image shows the golden in its place and vice versa; passing scenes are
// folded; a filter box hides scenes whose name, path and verdict do not contain its text.
// Orphan goldens are listed. Each scene is a `<section class="scene" data-verdict=…
// data-severity=…>` so tests (and people's own scripts) can read the page.
//
// Both list cases (golden_check.hpp): a scene checked at several frames is one section and one
// test case per frame, named <stem>.<frame>; otherwise one per scene, named <stem>.
//
// JUnit (`junit.xml`): one <testcase classname="golden" name="<case name>"> per case; FAILURE and
// MISMATCH are <failure>, FILE ERROR is <error>, a WARNING passes and says so in <system-out>;
// orphans are listed in the suite's <system-out>.

#include <filesystem>
#include <string>
#include <vector>

#include "brougham/golden/golden_check.hpp"

namespace brougham {

// What the page says about how it was made.
struct ReportContext {
    std::filesystem::path golden_dir;
    int threads = 0;
    bool update = false;
};

// One line about one comparison, e.g. "identical to golden_images/showcase.png" or
// "golden_images/showcase.png: 1234 pixels fail (0.53 % > 0.02 %), max 0.31 at (12, 40) G".
std::string describe_comparison(const GoldenComparison& comparison,
                                const CompareThresholds& thresholds);

// The scenes worst first, in the given order within a verdict.
std::vector<const SceneCheck*> scenes_worst_first(const GoldenCheckRun& run);

std::string check_report_html(const GoldenCheckRun& run, const ReportContext& context);
std::string check_report_junit(const GoldenCheckRun& run);

// Writes <report_dir>/index.html and <report_dir>/junit.xml, each atomically. Throws Error
// naming the file when one cannot be written. Returns the HTML page's path.
std::filesystem::path write_check_report(const GoldenCheckRun& run, const ReportContext& context,
                                         const std::filesystem::path& report_dir);

} // namespace brougham
