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
// JUnit (`junit.xml`): one <testcase classname="golden" name="<case name>"> per case — the name
// never carries the verdict, since CI servers key a test's history on it. FAILURE and MISMATCH
// are <failure>; a scene that does not parse is <failure type="SCENE ERROR"> whose message is
// its located error (file:line:col: key: what); any other FILE ERROR is <error>. A WARNING is
// <skipped type="WARNING" message="WARNING (passes): …">: JUnit has no warning status, and
// <skipped> is the one outcome besides pass and fail that GitLab (its test report and merge
// request widget) and Jenkins (the JUnit plugin) both draw visibly, with the message, while
// neither counts it as a failure — so the pipeline passes, as the exit code 1 lets it, and the
// case does not look like a plain pass. Every case's <system-out> has its comparisons in full;
// orphans are listed in the suite's <system-out>. Each case's time is its own parse, load,
// render and compare (golden_check.hpp), the suite's their sum.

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
