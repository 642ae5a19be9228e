#include "support/raster_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace brougham::raster_test {

glm::vec3 ndc_from_window(glm::dvec2 window, int width, int height, float z_ndc) {
    const double half_w = 0.5 * width, half_h = 0.5 * height;
    return {float((window.x - half_w) / half_w), float((half_h - window.y) / half_h), z_ndc};
}

Mesh window_mesh(const std::vector<WindowTriangle>& triangles, int width, int height) {
    Mesh mesh;
    for (const WindowTriangle& t : triangles)
        for (const glm::dvec2& p : t) {
            mesh.indices.push_back(std::uint32_t(mesh.positions.size()));
            mesh.positions.push_back(ndc_from_window(p, width, height));
        }
    return mesh;
}

Mesh triangle_mesh(const std::vector<std::array<glm::vec3, 3>>& triangles) {
    Mesh mesh;
    for (const auto& t : triangles)
        for (const glm::vec3& p : t) {
            mesh.indices.push_back(std::uint32_t(mesh.positions.size()));
            mesh.positions.push_back(p);
        }
    return mesh;
}

glm::dvec2 square_symmetry(int symmetry, glm::dvec2 p, int size) {
    const double s = size;
    if (symmetry & 4) p.x = s - p.x;                             // mirror first
    for (int r = 0; r < (symmetry & 3); ++r) p = {s - p.y, p.x}; // 90° about the centre
    return p;
}

CountMap& CountMap::operator+=(const CountMap& o) {
    for (std::size_t i = 0; i < counts.size(); ++i) counts[i] += o.counts[i];
    return *this;
}

int CountMap::max() const {
    return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

namespace {

double snap(double v) {
    return std::nearbyint(v * 256.0) / 256.0;
}

// Twice the signed area of (a, b, p) in y-down window space; exact for 1/256-grid inputs of
// the sizes the tests use (products of 2^-8 multiples below 2^21 px fit a double's 53 bits).
double cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Edge a–b of a triangle whose third vertex is c: is it a top or a left edge?
bool top_or_left(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    if (a.y == b.y) return c.y > a.y; // horizontal: top when the triangle lies below it
    // Not horizontal: left when c lies to the right of the line at c's height, i.e.
    // c.x − x_line(c.y) > 0; multiplied out by (b.y − a.y) to stay exact.
    const double right = (c.x - a.x) * (b.y - a.y) - (c.y - a.y) * (b.x - a.x);
    return (b.y > a.y) ? right > 0 : right < 0;
}

} // namespace

bool oracle_covers(const WindowTriangle& triangle, double sx, double sy) {
    std::array<glm::dvec2, 3> v;
    for (int i = 0; i < 3; ++i) v[i] = {snap(triangle[i].x), snap(triangle[i].y)};
    const glm::dvec2 p{sx, sy};
    for (int i = 0; i < 3; ++i) {
        const glm::dvec2 a = v[i], b = v[(i + 1) % 3], c = v[(i + 2) % 3];
        const double side_c = cross(a, b, c);
        if (side_c == 0) return false; // zero area
        const double side_p = cross(a, b, p);
        if (side_p == 0) {
            if (!top_or_left(a, b, c)) return false;
        } else if ((side_p > 0) != (side_c > 0)) {
            return false;
        }
    }
    return true;
}

CountMap oracle_overdraw(const std::vector<WindowTriangle>& triangles, int width, int height) {
    CountMap map(width, height);
    for (const WindowTriangle& t : triangles) {
        double lo_x = t[0].x, hi_x = t[0].x, lo_y = t[0].y, hi_y = t[0].y;
        for (const glm::dvec2& p : t) {
            lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
            lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
        }
        const int x0 = std::max(0, int(std::floor(lo_x)) - 1);
        const int x1 = std::min(width - 1, int(std::ceil(hi_x)) + 1);
        const int y0 = std::max(0, int(std::floor(lo_y)) - 1);
        const int y1 = std::min(height - 1, int(std::ceil(hi_y)) + 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                if (oracle_covers(t, x + 0.5, y + 0.5)) ++map.at(x, y);
    }
    return map;
}

// ---- Reports ------------------------------------------------------------------------------

namespace {

std::string where(int x, int y, const std::string& detail) {
    std::ostringstream s;
    s << "(" << x << ", " << y << ")";
    if (!detail.empty()) s << " " << detail;
    return s.str();
}

void list(std::ostringstream& out, const char* kind, const std::vector<std::string>& entries) {
    if (entries.empty()) return;
    constexpr std::size_t shown = 24;
    out << "  " << kind << ": " << entries.size() << " sample(s)\n";
    for (std::size_t i = 0; i < std::min(shown, entries.size()); ++i)
        out << "    " << entries[i] << "\n";
    if (entries.size() > shown) out << "    … and " << entries.size() - shown << " more\n";
}

} // namespace

void RasterReport::missing(int x, int y, const std::string& detail) {
    missing_.push_back(where(x, y, detail));
}
void RasterReport::overlapping(int x, int y, const std::string& detail) {
    overlapping_.push_back(where(x, y, detail));
}
void RasterReport::wrong_data(int x, int y, const std::string& detail) {
    wrong_.push_back(where(x, y, detail));
}

::testing::AssertionResult RasterReport::result() const {
    if (ok()) return ::testing::AssertionSuccess();
    std::ostringstream out;
    out << what_ << ": offending pixels (x right, y down from the top-left)\n";
    list(out, "MISSING", missing_);
    list(out, "OVERLAPPING", overlapping_);
    list(out, "WRONG DATA", wrong_);
    out << notes_;
    return ::testing::AssertionFailure() << out.str();
}

std::string overdraw_picture(const Framebuffer& fb) {
    std::string s;
    for (int y = 0; y < fb.height(); ++y) {
        s += "    ";
        for (int x = 0; x < fb.width(); ++x) {
            const std::uint32_t c = fb.overdraw()[fb.pixel_index(x, y)];
            s += c == 0 ? '.' : c > 9 ? '#' : char('0' + c);
        }
        s += "\n";
    }
    return s;
}

::testing::AssertionResult overdraw_matches(const CountMap& expected, const Framebuffer& fb) {
    RasterReport report("overdraw");
    if (expected.width != fb.width() || expected.height != fb.height())
        return ::testing::AssertionFailure()
               << "expected map is " << expected.width << "×" << expected.height << ", framebuffer "
               << fb.width() << "×" << fb.height();
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const int want = expected.at(x, y);
            const int got = int(fb.overdraw()[fb.pixel_index(x, y)]);
            const std::string detail =
                "expected " + std::to_string(want) + " fragment(s), got " + std::to_string(got);
            if (got < want) report.missing(x, y, detail);
            if (got > want) report.overlapping(x, y, detail);
        }
    if (!report.ok() && fb.width() <= 64 && fb.height() <= 64)
        report.note("  got:\n" + overdraw_picture(fb));
    return report.result();
}

::testing::AssertionResult coverage_matches(const std::vector<std::string>& picture,
                                            const Framebuffer& fb) {
    RasterReport report("coverage");
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const char c = (std::size_t(y) < picture.size() && std::size_t(x) < picture[y].size())
                               ? picture[y][x]
                               : '.';
            const int want = c == '.' ? 0 : 1;
            const int got = int(fb.overdraw()[fb.pixel_index(x, y)]);
            const std::string counts =
                "expected " + std::to_string(want) + " fragment(s), got " + std::to_string(got);
            if (got < want) report.missing(x, y, counts);
            if (got > want) report.overlapping(x, y, counts);
            if (want == 1 && got == 1) {
                const std::uint32_t id = fb.object_ids()[fb.sample_index(x, y, 0)];
                if (id != std::uint32_t(c - '0'))
                    report.wrong_data(x, y,
                                      "expected object " + std::string(1, c) + ", got " +
                                          std::to_string(id));
            }
        }
    if (!report.ok()) {
        std::string want;
        for (const std::string& row : picture) want += "    " + row + "\n";
        std::string ids;
        for (int y = 0; y < fb.height(); ++y) {
            ids += "    ";
            for (int x = 0; x < fb.width(); ++x) {
                const std::uint32_t id = fb.object_ids()[fb.sample_index(x, y, 0)];
                ids += id == 0 ? '.' : id > 9 ? '#' : char('0' + id);
            }
            ids += "\n";
        }
        report.note("  expected:\n" + want + "  got (object ids):\n" + ids + "  got (overdraw):\n" +
                    overdraw_picture(fb));
    }
    return report.result();
}

} // namespace brougham::raster_test
