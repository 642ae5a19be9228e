// The JUnit XML report of a golden check (check_report.hpp), in the dialect Jenkins, GitLab and
// GitHub test reporters read: testsuites > testsuite > testcase with failure / error / skipped.
#include "brougham/golden/check_report.hpp"

#include <cstdio>
#include <sstream>

#include "golden/markup_escape.hpp"

namespace brougham {

namespace {

std::string seconds(double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f", s);
    return buffer;
}

// How a case is reported: a scene that does not parse fails with its located message (the
// scene is what is wrong); any other FILE ERROR is an error; FAILURE and MISMATCH fail; a
// WARNING is <skipped> (see check_report.hpp); PASS has no element.
enum class Outcome { pass, skipped, failure, error };

Outcome outcome_of(const SceneCheck& s) {
    if (s.verdict == Verdict::file_error) return s.scene_error ? Outcome::failure : Outcome::error;
    if (int(s.verdict) >= int(Verdict::failure)) return Outcome::failure;
    if (s.verdict == Verdict::warning) return Outcome::skipped;
    return Outcome::pass;
}

} // namespace

std::string check_report_junit(const GoldenCheckRun& run) {
    std::size_t failures = 0, errors = 0, skipped = 0;
    double total = 0;
    for (const SceneCheck& s : run.scenes) {
        const Outcome o = outcome_of(s);
        failures += o == Outcome::failure;
        errors += o == Outcome::error;
        skipped += o == Outcome::skipped;
        total += s.seconds;
    }
    std::ostringstream out;
    const std::string counts = "tests=\"" + std::to_string(run.scenes.size()) + "\" failures=\"" +
                               std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                               "\" skipped=\"" + std::to_string(skipped) + "\" time=\"" +
                               seconds(total) + "\"";
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<testsuites name=\"brougham check\" " << counts << ">\n"
        << "  <testsuite name=\"golden\" " << counts << ">\n";
    for (const SceneCheck& s : run.scenes) {
        std::string details, headline = s.error; // headline: what the verdict is about
        if (!s.error.empty()) details += s.error + "\n";
        for (const GoldenComparison& g : s.comparisons) {
            const std::string line = describe_comparison(g, s.thresholds);
            details += std::string(verdict_name(g.result.verdict)) + ": " + line + "\n";
            if (headline.empty() && g.result.verdict == s.verdict) headline = line;
        }
        for (const std::string& w : s.warnings) details += "warning: " + w + "\n";

        out << "    <testcase classname=\"golden\" name=\"" << markup_escaped(s.name)
            << "\" file=\"" << markup_escaped(s.scene_file.string()) << "\" time=\""
            << seconds(s.seconds) << "\">\n";
        switch (outcome_of(s)) {
        case Outcome::error:
            out << "      <error type=\"FILE ERROR\" message=\"" << markup_escaped(headline)
                << "\">" << markup_escaped(details) << "</error>\n";
            break;
        case Outcome::failure:
            out << "      <failure type=\""
                << (s.scene_error ? "SCENE ERROR" : verdict_name(s.verdict)) << "\" message=\""
                << markup_escaped(headline) << "\">" << markup_escaped(details) << "</failure>\n";
            break;
        case Outcome::skipped:
            out << "      <skipped type=\"WARNING\" message=\"WARNING (passes): "
                << markup_escaped(headline) << "\">" << markup_escaped(details) << "</skipped>\n";
            break;
        case Outcome::pass:
            break;
        }
        out << "      <system-out>" << markup_escaped(details) << "</system-out>\n"
            << "    </testcase>\n";
    }
    out << "    <system-out>";
    for (const auto& o : run.orphans)
        out << "orphan golden (no checked scene or frame uses it): " << markup_escaped(o.string())
            << "\n";
    out << "</system-out>\n  </testsuite>\n</testsuites>\n";
    return out.str();
}

} // namespace brougham
