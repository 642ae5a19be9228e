#include "assets/polygon_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace brougham {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

struct Point {
    double x, y;
};

double cross(Point o, Point a, Point b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

std::vector<Triangle> fan(std::size_t n) {
    std::vector<Triangle> triangles;
    triangles.reserve(n - 2);
    for (std::size_t k = 1; k + 1 < n; ++k)
        triangles.push_back({0, std::uint32_t(k), std::uint32_t(k + 1)});
    return triangles;
}

// The sweep over a counter-clockwise polygon `p` (monotone pieces, then their triangles).
class MonotoneTriangulator {
public:
    explicit MonotoneTriangulator(std::vector<Point> p)
        : p_(std::move(p))
        , n_(p_.size())
        , helper_(n_, 0)
        , edge_slot_(n_)
        , in_status_(n_, false) {}

    // False when the sweep met something a simple polygon cannot have.
    bool run(std::vector<Triangle>& out) {
        std::vector<std::uint32_t> order(n_);
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return above(a, b); });
        edges_.reserve(2 * n_);
        for (std::uint32_t i = 0; i < n_; ++i) connect(i, next(i));
        for (std::uint32_t v : order)
            if (!handle(v)) return false;
        return split_and_triangulate(out);
    }

private:
    std::uint32_t next(std::uint32_t i) const { return i + 1 == n_ ? 0 : i + 1; }
    std::uint32_t prev(std::uint32_t i) const { return i == 0 ? std::uint32_t(n_ - 1) : i - 1; }

    // The sweep order: higher y first, then smaller x, then the lower index (a strict order even
    // for repeated points).
    bool above(std::uint32_t a, std::uint32_t b) const {
        if (p_[a].y != p_[b].y) return p_[a].y > p_[b].y;
        if (p_[a].x != p_[b].x) return p_[a].x < p_[b].x;
        return a < b;
    }

    // Where edge i (from i to next(i)) crosses the sweep line through the current vertex.
    double x_at_sweep(std::uint32_t edge) const {
        const Point a = p_[edge], b = p_[next(edge)];
        if (a.y == b.y) return std::clamp(sweep_.x, std::min(a.x, b.x), std::max(a.x, b.x));
        const double t = (sweep_.y - a.y) / (b.y - a.y);
        return a.x + t * (b.x - a.x);
    }

    struct EdgeOrder {
        const MonotoneTriangulator* self;
        using is_transparent = void;
        bool operator()(std::uint32_t a, std::uint32_t b) const {
            const double xa = self->x_at_sweep(a), xb = self->x_at_sweep(b);
            if (xa != xb) return xa < xb;
            return a < b;
        }
        bool operator()(std::uint32_t a, double x) const { return self->x_at_sweep(a) < x; }
        bool operator()(double x, std::uint32_t b) const { return x < self->x_at_sweep(b); }
    };

    void connect(std::uint32_t a, std::uint32_t b) { edges_.push_back({a, b}); }

    bool is_merge(std::uint32_t v) const {
        return above(prev(v), v) && above(next(v), v) && cross(p_[prev(v)], p_[v], p_[next(v)]) < 0;
    }

    void insert(std::uint32_t edge) {
        if (in_status_[edge]) status_.erase(edge_slot_[edge]);
        edge_slot_[edge] = status_.insert(edge).first;
        in_status_[edge] = true;
        helper_[edge] = edge;
    }
    bool erase(std::uint32_t edge) {
        if (!in_status_[edge]) return false;
        status_.erase(edge_slot_[edge]);
        in_status_[edge] = false;
        return true;
    }
    // The edge of the status directly left of the current vertex.
    bool left_of(std::uint32_t v, std::uint32_t& edge) const {
        auto it = status_.lower_bound(p_[v].x);
        if (it == status_.begin()) return false;
        edge = *std::prev(it);
        return true;
    }

    bool handle(std::uint32_t v) {
        sweep_ = p_[v];
        const std::uint32_t before = prev(v), after = next(v);
        const bool prev_below = above(v, before), next_below = above(v, after);
        const bool convex = cross(p_[before], p_[v], p_[after]) > 0;
        std::uint32_t left = 0;
        if (prev_below && next_below) {
            if (convex) { // start
                insert(v);
                return true;
            }
            // split
            if (!left_of(v, left)) return false;
            connect(v, helper_[left]);
            helper_[left] = v;
            insert(v);
            return true;
        }
        if (!prev_below && !next_below) {
            if (is_merge(helper_[before])) connect(v, helper_[before]);
            if (!erase(before)) return false;
            if (!convex) { // merge
                if (!left_of(v, left)) return false;
                if (is_merge(helper_[left])) connect(v, helper_[left]);
                helper_[left] = v;
            }
            return true;
        }
        if (!prev_below) { // regular, the interior to the right: the polygon goes down here
            if (is_merge(helper_[before])) connect(v, helper_[before]);
            if (!erase(before)) return false;
            insert(v);
            return true;
        }
        if (!left_of(v, left)) return false; // regular, the interior to the left
        if (is_merge(helper_[left])) connect(v, helper_[left]);
        helper_[left] = v;
        return true;
    }

    // Walks the faces of the polygon cut by its diagonals and triangulates each. The graph is
    // kept flat (each vertex's neighbours in one array, counter-clockwise by angle) so that a
    // million corners cost a few allocations, not a million.
    bool split_and_triangulate(std::vector<Triangle>& out) {
        std::vector<std::uint32_t> offset(n_ + 1, 0);
        for (const auto& [a, b] : edges_) {
            ++offset[a + 1];
            ++offset[b + 1];
        }
        for (std::size_t v = 0; v < n_; ++v) offset[v + 1] += offset[v];
        std::vector<std::uint32_t> around(offset[n_]);
        std::vector<double> angles(offset[n_]);
        {
            std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
            for (const auto& [a, b] : edges_) {
                around[fill[a]++] = b;
                around[fill[b]++] = a;
            }
        }
        std::vector<std::pair<double, std::uint32_t>> scratch;
        for (std::uint32_t v = 0; v < n_; ++v) {
            scratch.clear();
            for (std::uint32_t k = offset[v]; k < offset[v + 1]; ++k)
                scratch.push_back({pseudo_angle(v, around[k]), around[k]});
            std::sort(scratch.begin(), scratch.end());
            scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
            std::uint32_t k = offset[v];
            for (const auto& [a, w] : scratch) {
                angles[k] = a;
                around[k++] = w;
            }
            for (; k < offset[v + 1]; ++k) around[k] = no_vertex; // duplicates removed
        }
        auto degree = [&](std::uint32_t v) {
            std::uint32_t end = offset[v + 1];
            while (end > offset[v] && around[end - 1] == no_vertex) --end;
            return end - offset[v];
        };
        // The slot of half-edge v→w in v's list, or none.
        auto slot = [&](std::uint32_t v, std::uint32_t w) -> std::uint32_t {
            const std::uint32_t begin = offset[v], end = begin + degree(v);
            const double a = pseudo_angle(v, w);
            auto first = std::lower_bound(angles.begin() + begin, angles.begin() + end, a);
            for (auto k = std::uint32_t(first - angles.begin()); k < end && angles[k] == a; ++k)
                if (around[k] == w) return k;
            return no_vertex;
        };
        std::vector<bool> used(around.size(), false);
        std::vector<std::uint32_t> face;
        for (std::uint32_t start = 0; start < n_; ++start) {
            const std::uint32_t first = slot(start, next(start));
            if (first == no_vertex) return false;
            if (used[first]) continue;
            used[first] = true;
            face.clear();
            face.push_back(start);
            std::uint32_t u = start, v = next(start);
            for (std::size_t steps = 0; v != start; ++steps) {
                if (steps > around.size()) return false;
                face.push_back(v);
                const std::uint32_t from = slot(v, u);
                if (from == no_vertex) return false;
                const std::uint32_t deg = degree(v), local = from - offset[v];
                const std::uint32_t to = offset[v] + (local + deg - 1) % deg; // clockwise after u
                if (used[to]) return false;
                used[to] = true;
                u = v;
                v = around[to];
            }
            if (face.size() < 3 || !triangulate_monotone(face, out)) return false;
        }
        return true;
    }

    static constexpr std::uint32_t no_vertex = 0xFFFFFFFFu;

    // A number increasing with the direction's angle in (−π, π] (no trigonometry).
    double pseudo_angle(std::uint32_t v, std::uint32_t w) const {
        const double dx = p_[w].x - p_[v].x, dy = p_[w].y - p_[v].y;
        const double t = dx / (std::abs(dx) + std::abs(dy));
        if (!std::isfinite(t)) return 0;
        return dy >= 0 ? 1 - t : 3 + t; // in [0, 4), counter-clockwise from +x
    }

    // The stack algorithm on one y-monotone piece, given counter-clockwise.
    bool triangulate_monotone(const std::vector<std::uint32_t>& face, std::vector<Triangle>& out) {
        const std::size_t k = face.size();
        if (k == 3) {
            out.push_back({face[0], face[1], face[2]});
            return true;
        }
        std::size_t top = 0, bottom = 0;
        for (std::size_t i = 1; i < k; ++i) {
            if (above(face[i], face[top])) top = i;
            if (above(face[bottom], face[i])) bottom = i;
        }
        // From the top, counter-clockwise goes down the left chain to the bottom; the rest,
        // clockwise from the top, is the right chain. Merged by the sweep order.
        std::vector<std::pair<std::uint32_t, bool>> sorted; // vertex, on the left chain
        sorted.reserve(k);
        sorted.push_back({face[top], true});
        std::size_t l = (top + 1) % k, r = (top + k - 1) % k;
        const std::size_t left_end = (bottom + 1) % k; // one past the bottom, going left
        bool left_open = true, right_open = r != bottom;
        while (left_open || right_open) {
            if (left_open && (!right_open || above(face[l], face[r]))) {
                sorted.push_back({face[l], true});
                l = (l + 1) % k;
                left_open = l != left_end;
            } else {
                sorted.push_back({face[r], false});
                r = (r + k - 1) % k;
                right_open = r != bottom;
            }
        }
        if (sorted.size() != k) return false;
        std::vector<std::pair<std::uint32_t, bool>> stack{sorted[0], sorted[1]};
        for (std::size_t j = 2; j + 1 < k; ++j) {
            const auto u = sorted[j];
            if (u.second != stack.back().second) {
                for (std::size_t s = 0; s + 1 < stack.size(); ++s)
                    out.push_back({u.first, stack[s].first, stack[s + 1].first});
                const auto last = stack.back();
                stack = {last, u};
            } else {
                auto last = stack.back();
                stack.pop_back();
                while (!stack.empty()) {
                    const double c = cross(p_[stack.back().first], p_[last.first], p_[u.first]);
                    if (!(u.second ? c > 0 : c < 0)) break;
                    out.push_back({u.first, last.first, stack.back().first});
                    last = stack.back();
                    stack.pop_back();
                }
                stack.push_back(last);
                stack.push_back(u);
            }
        }
        const auto u = sorted[k - 1];
        for (std::size_t s = 0; s + 1 < stack.size(); ++s)
            out.push_back({u.first, stack[s].first, stack[s + 1].first});
        return true;
    }

    std::vector<Point> p_;
    std::size_t n_;
    Point sweep_{0, 0};
    std::set<std::uint32_t, EdgeOrder> status_{EdgeOrder{this}};
    std::vector<std::uint32_t> helper_;
    std::vector<std::set<std::uint32_t, EdgeOrder>::iterator> edge_slot_; // valid if in_status_
    std::vector<bool> in_status_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_; // polygon edges and diagonals
};

} // namespace

std::vector<Triangle> triangulate_polygon(std::span<const glm::dvec3> corners) {
    const std::size_t n = corners.size();
    if (n < 3) return {};
    // Newell's normal; drop its largest component to project.
    glm::dvec3 normal(0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3& a = corners[i];
        const glm::dvec3& b = corners[(i + 1) % n];
        normal.x += (a.y - b.y) * (a.z + b.z);
        normal.y += (a.z - b.z) * (a.x + b.x);
        normal.z += (a.x - b.x) * (a.y + b.y);
    }
    const glm::dvec3 size(std::abs(normal.x), std::abs(normal.y), std::abs(normal.z));
    if (!(size.x + size.y + size.z > 0) || !std::isfinite(size.x + size.y + size.z)) return fan(n);
    const int drop = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
    const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
    std::vector<Point> points(n);
    double area = 0;
    for (std::size_t i = 0; i < n; ++i) points[i] = {corners[i][u], corners[i][v]};
    for (std::size_t i = 0; i < n; ++i)
        area += points[i].x * points[(i + 1) % n].y - points[(i + 1) % n].x * points[i].y;
    if (!(std::abs(area) > 0) || !std::isfinite(area)) return fan(n);
    // The sweep wants counter-clockwise: mirror a clockwise projection.
    const bool mirrored = area < 0;
    if (mirrored)
        for (Point& p : points) p.x = -p.x;

    std::vector<Triangle> triangles;
    triangles.reserve(n - 2);
    MonotoneTriangulator sweep(points);
    bool ok = sweep.run(triangles) && triangles.size() == n - 2;
    // Each triangle in the face's order, and together they must cover the polygon once.
    double covered = 0;
    for (Triangle& t : triangles) {
        std::sort(t.begin(), t.end());
        if (!ok) break;
        const double c = cross(points[t[0]], points[t[1]], points[t[2]]);
        if (c < 0) ok = false;
        covered += c;
    }
    const double total = std::abs(area);
    if (!ok || !(std::abs(covered - total) <= 1e-6 * total)) return fan(n);
    return triangles;
}

} // namespace brougham
