// The JUnit XML report of a golden check (check_report.hpp), in the dialect Jenkins, GitLab and
// GitHub test reporters read: testsuites > testsuite > testcase with failure / error.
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

} // namespace

std::string check_report_junit(const GoldenCheckRun& run) {
    std::size_t failures = 0, errors = 0;
    double total = 0;
    for (const SceneCheck& s : run.scenes) {
        if (s.verdict == Verdict::file_error)
            ++errors;
        else if (int(s.verdict) >= int(Verdict::failure))
            ++failures;
        total += s.seconds;
    }
    std::ostringstream out;
    const std::string counts = "tests=\"" + std::to_string(run.scenes.size()) + "\" failures=\"" +
                               std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                               "\" time=\"" + seconds(total) + "\"";
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<testsuites name=\"brougham check\" " << counts << ">\n"
        << "  <testsuite name=\"golden\" " << counts << " skipped=\"0\">\n";
    for (const SceneCheck& s : run.scenes) {
        std::string details;
        if (!s.error.empty()) details += s.error + "\n";
        for (const GoldenComparison& g : s.comparisons)
            details += std::string(verdict_name(g.result.verdict)) + ": " +
                       describe_comparison(g, s.thresholds) + "\n";
        for (const std::string& w : s.warnings) details += "warning: " + w + "\n";

        out << "    <testcase classname=\"golden\" name=\"" << markup_escaped(s.name)
            << "\" file=\"" << markup_escaped(s.scene_file.string()) << "\" time=\""
            << seconds(s.seconds) << "\">\n";
        const std::string first_line = details.substr(0, details.find('\n'));
        if (s.verdict == Verdict::file_error)
            out << "      <error type=\"FILE ERROR\" message=\"" << markup_escaped(first_line)
                << "\">" << markup_escaped(details) << "</error>\n";
        else if (int(s.verdict) >= int(Verdict::failure))
            out << "      <failure type=\"" << verdict_name(s.verdict) << "\" message=\""
                << markup_escaped(first_line) << "\">" << markup_escaped(details) << "</failure>\n";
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
