// delaunay_interior_reference.cpp — see delaunay_interior_reference.hpp.
#include "delaunay_interior_reference.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "cmbg/polygon.hpp"

namespace cmbg::detail {
namespace {

// The constants of delaunay_interior.cpp.
constexpr double kSkinnyRatio = 1.0;
constexpr double kMaxInteriorFraction = 0.25;
constexpr std::size_t kMaxCavity = 64;
constexpr int kMaxRepairRounds = 4;

std::vector<std::uint32_t> triangle_owners(const SubdividedSlice& sub, const Triangulation& dt,
                                           const std::vector<std::uint8_t>& ccw) {
    const std::size_t nt = dt.triangle_count();
    std::vector<std::uint32_t> region(nt, kNone), owner_of_region;
    std::vector<TriangleIndex> stack;
    for (TriangleIndex s = 0; s < nt; ++s) {
        if (region[s] != kNone) continue;
        const std::uint32_t r = static_cast<std::uint32_t>(owner_of_region.size());
        owner_of_region.push_back(kNone);
        region[s] = r;
        stack.push_back(s);
        while (!stack.empty()) {
            const TriangleIndex t = stack.back();
            stack.pop_back();
            for (HalfedgeIndex e = 3 * t; e < 3 * t + 3; ++e) {
                const VertexIndex a = dt.triangles[e], b = dt.triangles[next_halfedge(e)];
                if (sub.is_subsegment(a, b)) {
                    const bool forwards = sub.next[a] == b;
                    const std::uint32_t c = sub.contour_of[a];
                    if (forwards == (ccw[c] != 0)) owner_of_region[r] = c;
                    continue;
                }
                const HalfedgeIndex f = dt.halfedges[e];
                if (f != kNone && region[triangle_of(f)] == kNone) {
                    region[triangle_of(f)] = r;
                    stack.push_back(triangle_of(f));
                }
            }
        }
    }
    std::vector<std::uint32_t> owner(nt);
    for (TriangleIndex t = 0; t < nt; ++t) owner[t] = owner_of_region[region[t]];
    return owner;
}

double dist2(Point2 a, Point2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

bool clear_of_subsegments(const SubdividedSlice& sub, const Triangulation& dt, Point2 c, TriangleIndex u) {
    std::vector<TriangleIndex> cavity{u};
    std::vector<std::uint8_t> in_cavity(dt.triangle_count(), 0);
    in_cavity[u] = 1;
    for (std::size_t k = 0; k < cavity.size(); ++k) {
        if (cavity.size() > kMaxCavity) return false;
        const TriangleIndex t = cavity[k];
        for (HalfedgeIndex e = 3 * t; e < 3 * t + 3; ++e) {
            const VertexIndex a = dt.triangles[e], b = dt.triangles[next_halfedge(e)];
            if (sub.is_subsegment(a, b)) {
                if (dot2d(sub.points[a], sub.points[b], c) != Sign::Positive) return false;
                continue;
            }
            const HalfedgeIndex f = dt.halfedges[e];
            if (f == kNone) continue;
            const TriangleIndex g = triangle_of(f);
            if (in_cavity[g]) continue;
            const Point2 p = sub.points[dt.triangles[3 * g]], q = sub.points[dt.triangles[3 * g + 1]],
                         r = sub.points[dt.triangles[3 * g + 2]];
            if (incircle(p, q, r, c) != Sign::Negative) {
                cavity.push_back(g);
                in_cavity[g] = 1;
            }
        }
    }
    return true;
}

struct Accepted {
    Point2 point;
    std::uint32_t owner;
};

void append_interior(SubdividedSlice& sub, const std::vector<Accepted>& accepted, std::size_t nc) {
    sub.points.resize(sub.ring_point_count);
    for (const Accepted& a : accepted) {
        sub.points.push_back(a.point);
        sub.contour_of.push_back(a.owner);
        sub.next.push_back(kNone);
        ++sub.interior_offsets[a.owner + 1];
    }
    for (std::size_t c = 0; c < nc; ++c) sub.interior_offsets[c + 1] += sub.interior_offsets[c];
    for (VertexIndex v = sub.ring_point_count; v < sub.points.size(); ++v) sub.interior_vertices.push_back(v);
}

}  // namespace

void add_interior_points_reference(const Slice& slice, ConformingSlice& cs) {
    SubdividedSlice& sub = cs.sub;
    const std::size_t nc = sub.contour_count();
    sub.ring_point_count = static_cast<std::uint32_t>(sub.points.size());
    sub.interior_offsets.assign(nc + 1, 0);
    sub.interior_vertices.clear();
    const Triangulation dt0 = cs.dt;
    if (dt0.triangle_count() == 0) return;
    std::vector<std::uint8_t> ccw(nc);
    for (std::size_t c = 0; c < nc; ++c) ccw[c] = ring_orientation(slice.contours[c].points) == Sign::Positive;
    const std::vector<std::uint32_t> owner = triangle_owners(sub, dt0, ccw);
    struct Candidate {
        double radius2;
        TriangleIndex t;
    };
    std::vector<Candidate> cands;
    for (TriangleIndex t = 0; t < dt0.triangle_count(); ++t) {
        if (owner[t] == kNone) continue;
        const Point2 a = sub.points[dt0.triangles[3 * t]], b = sub.points[dt0.triangles[3 * t + 1]],
                     c = sub.points[dt0.triangles[3 * t + 2]];
        const double shortest = std::min({dist2(a, b), dist2(b, c), dist2(c, a)});
        const double r2 = dist2(circumcenter(sub.points, dt0, t), a);
        if (r2 > kSkinnyRatio * kSkinnyRatio * shortest) cands.push_back({r2, t});
    }
    std::sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
        return x.radius2 > y.radius2 || (x.radius2 == y.radius2 && x.t < y.t);
    });
    const std::size_t budget =
        static_cast<std::size_t>(kMaxInteriorFraction * static_cast<double>(sub.ring_point_count));
    std::vector<std::uint8_t> taken(dt0.triangle_count(), 0);
    std::vector<Accepted> accepted;
    for (const Candidate& k : cands) {
        if (accepted.size() >= budget) break;
        const Point2 c = circumcenter(sub.points, dt0, k.t);
        if (!std::isfinite(c.x) || !std::isfinite(c.y)) continue;
        const TriangleIndex u = locate_triangle(sub.points, dt0, c, k.t);
        if (u == kNone || owner[u] != owner[k.t] || taken[u]) continue;
        bool at_vertex = false;
        for (int i = 0; i < 3; ++i) at_vertex |= sub.points[dt0.triangles[3 * u + i]] == c;
        if (at_vertex || !clear_of_subsegments(sub, dt0, c, u)) continue;
        taken[u] = 1;
        accepted.push_back({c, owner[k.t]});
    }
    if (accepted.empty()) return;
    std::stable_sort(accepted.begin(), accepted.end(),
                     [](const Accepted& x, const Accepted& y) { return x.owner < y.owner; });
    Triangulation dt;
    for (int round = 0; round <= kMaxRepairRounds; ++round) {
        sub.points.resize(sub.ring_point_count);
        for (const Accepted& a : accepted) sub.points.push_back(a.point);
        dt = triangulate(sub.points);
        std::vector<std::pair<Point2, Point2>> lost;
        for (VertexIndex v = 0; v < sub.ring_point_count; ++v)
            if (sub.next[v] != kNone && dt.find_edge(v, sub.next[v]) == kNone)
                lost.push_back({sub.points[v], sub.points[sub.next[v]]});
        if (lost.empty() && dt.duplicates.empty()) break;
        if (round == kMaxRepairRounds) {
            accepted.clear();
            sub.points.resize(sub.ring_point_count);
            dt = triangulate(sub.points);
            break;
        }
        std::vector<std::uint8_t> drop(accepted.size(), 0);
        for (const Duplicate& d : dt.duplicates)
            if (d.vertex >= sub.ring_point_count) drop[d.vertex - sub.ring_point_count] = 1;
        for (std::size_t i = 0; i < accepted.size(); ++i)
            for (const auto& [a, b] : lost) {
                const Point2 m{(a.x + b.x) / 2, (a.y + b.y) / 2};
                if (dist2(accepted[i].point, m) <= 4.0 * dist2(a, b)) drop[i] = 1;
            }
        std::vector<Accepted> kept;
        for (std::size_t i = 0; i < accepted.size(); ++i)
            if (!drop[i]) kept.push_back(accepted[i]);
        if (kept.size() == accepted.size()) kept.clear();
        accepted.swap(kept);
    }
    append_interior(sub, accepted, nc);
    cs.dt = std::move(dt);
    cs.stats.interior_points = accepted.size();
}

}  // namespace cmbg::detail
