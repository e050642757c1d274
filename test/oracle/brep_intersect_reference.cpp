// brep_intersect_reference.cpp — the straightforward exact pair test and an
// all-pairs self-intersection report (brep_intersect_reference.hpp), kept
// out of libcmbg.a as the reference that the fast test
// (src/brep_intersect_pair.cpp, src/brep_intersect.cpp) is checked against
// in the tests. Same definitions as brep.hpp's
// find_self_intersections: corners are shared when their coordinates are
// equal; closed triangles count when they meet beyond their shared part.
//   - no shared corner: the closed triangles meet iff an edge of one meets
//     the other (true in the coplanar case as well);
//   - one shared corner v, T = (v, a, b), U = (v, c, d): they meet beyond v
//     iff segment ab meets U or segment cd meets T;
//   - a shared edge ab, T = (a, b, p), U = (a, b, q): beyond ab iff the two
//     are coplanar and p, q lie on the same side of ab;
//   - three shared corners: the same triangle twice, which counts.
// Every orient3d is evaluated (no shortcuts); the report tests all pairs
// whose boxes overlap: O(n^2), for small test meshes only.
#include <algorithm>
#include <cmath>

#include "brep_intersect_reference.hpp"
#include "../../src/brep_internal.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace {

/// A projection in which triangle abc keeps nonzero area (-1 if none: degenerate).
int good_projection(const Point3& a, const Point3& b, const Point3& c) {
    for (int drop = 2; drop >= 0; --drop)
        if (orient2d(detail::project(a, drop), detail::project(b, drop), detail::project(c, drop)) != Sign::Zero)
            return drop;
    return -1;
}

/// Whether the closed segments pq and rs of the plane meet.
bool segments_meet_2d(Point2 p, Point2 q, Point2 r, Point2 s) {
    const Sign o1 = orient2d(p, q, r), o2 = orient2d(p, q, s);
    const Sign o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
    if (o1 != Sign::Zero && o1 == o2) return false;
    if (o3 != Sign::Zero && o3 == o4) return false;
    if (o1 != Sign::Zero || o2 != Sign::Zero) return true;  // proper or touching crossing
    // Collinear: do the extents overlap? Compare along the dominant axis.
    const bool use_x = std::fabs(q.x - p.x) + std::fabs(s.x - r.x) >=
                       std::fabs(q.y - p.y) + std::fabs(s.y - r.y);
    const double a0 = use_x ? p.x : p.y, a1 = use_x ? q.x : q.y;
    const double b0 = use_x ? r.x : r.y, b1 = use_x ? s.x : s.y;
    return std::max(std::min(a0, a1), std::min(b0, b1)) <= std::min(std::max(a0, a1), std::max(b0, b1));
}

/// Whether p lies in the closed triangle abc (any orientation, nonzero area).
bool point_in_triangle_2d(Point2 p, Point2 a, Point2 b, Point2 c) {
    const int s1 = to_int(orient2d(a, b, p)), s2 = to_int(orient2d(b, c, p)),
              s3 = to_int(orient2d(c, a, p));
    const bool neg = s1 < 0 || s2 < 0 || s3 < 0, pos = s1 > 0 || s2 > 0 || s3 > 0;
    return !(neg && pos);
}

/// Whether the closed segment pq meets the closed triangle abc, all in one plane.
bool segment_meets_triangle_coplanar(const Point3& p, const Point3& q, const Point3& a,
                                     const Point3& b, const Point3& c) {
    const int d = good_projection(a, b, c);
    const Point2 p2 = detail::project(p, d), q2 = detail::project(q, d);
    const Point2 a2 = detail::project(a, d), b2 = detail::project(b, d), c2 = detail::project(c, d);
    return point_in_triangle_2d(p2, a2, b2, c2) || point_in_triangle_2d(q2, a2, b2, c2) ||
           segments_meet_2d(p2, q2, a2, b2) || segments_meet_2d(p2, q2, b2, c2) ||
           segments_meet_2d(p2, q2, c2, a2);
}

/// Whether the closed segment pq meets the closed triangle abc (nonzero area).
bool segment_meets_triangle(const Point3& p, const Point3& q, const Point3& a, const Point3& b,
                            const Point3& c) {
    const Sign op = orient3d(a, b, c, p), oq = orient3d(a, b, c, q);
    if (op != Sign::Zero && op == oq) return false;
    if (op == Sign::Zero && oq == Sign::Zero) return segment_meets_triangle_coplanar(p, q, a, b, c);
    // The line pq leaves the plane: it passes through the closed triangle
    // iff it is not strictly on opposite sides of two of the edges.
    const int s1 = to_int(orient3d(p, q, a, b)), s2 = to_int(orient3d(p, q, b, c)),
              s3 = to_int(orient3d(p, q, c, a));
    const bool neg = s1 < 0 || s2 < 0 || s3 < 0, pos = s1 > 0 || s2 > 0 || s3 > 0;
    return !(neg && pos);
}

/// Whether all of q0, q1, q2 lie strictly on one side of the plane abc.
bool strictly_one_side(const Point3& a, const Point3& b, const Point3& c, const Point3& q0,
                       const Point3& q1, const Point3& q2) {
    const Sign s = orient3d(a, b, c, q0);
    return s != Sign::Zero && orient3d(a, b, c, q1) == s && orient3d(a, b, c, q2) == s;
}

/// The exact pair test on corner positions (see the file comment).
bool pair_intersects(const Point3 (&t)[3], const Point3 (&u)[3]) {
    int shared = 0, ti[3] = {-1, -1, -1}, uj[3] = {-1, -1, -1};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (detail::point_same(t[i], u[j])) {
                ti[shared] = i;
                uj[shared] = j;
                ++shared;
            }
    if (shared >= 3) return true;
    if (shared == 2) {
        const Point3& a = t[ti[0]];
        const Point3& b = t[ti[1]];
        const Point3& p = t[3 - ti[0] - ti[1]];
        const Point3& q = u[3 - uj[0] - uj[1]];
        if (orient3d(a, b, p, q) != Sign::Zero) return false;
        const int d = good_projection(a, b, p);
        return orient2d(detail::project(a, d), detail::project(b, d), detail::project(p, d)) ==
               orient2d(detail::project(a, d), detail::project(b, d), detail::project(q, d));
    }
    if (shared == 1) {
        const int i = ti[0], j = uj[0];
        const Point3& a = t[(i + 1) % 3];
        const Point3& b = t[(i + 2) % 3];
        const Point3& c = u[(j + 1) % 3];
        const Point3& d = u[(j + 2) % 3];
        if (strictly_one_side(t[0], t[1], t[2], c, d, d)) return false;
        if (strictly_one_side(u[0], u[1], u[2], a, b, b)) return false;
        return segment_meets_triangle(a, b, u[0], u[1], u[2]) ||
               segment_meets_triangle(c, d, t[0], t[1], t[2]);
    }
    if (strictly_one_side(t[0], t[1], t[2], u[0], u[1], u[2])) return false;
    if (strictly_one_side(u[0], u[1], u[2], t[0], t[1], t[2])) return false;
    for (int i = 0; i < 3; ++i) {
        if (segment_meets_triangle(t[i], t[(i + 1) % 3], u[0], u[1], u[2])) return true;
        if (segment_meets_triangle(u[i], u[(i + 1) % 3], t[0], t[1], t[2])) return true;
    }
    return false;
}

}  // namespace

namespace detail {

bool triangles_intersect_reference(const TriangleMesh& mesh, std::uint32_t t, std::uint32_t u) {
    Point3 pt[3], pu[3];
    for (int i = 0; i < 3; ++i) {
        pt[i] = mesh.vertices[mesh.triangles[t][i]];
        pu[i] = mesh.vertices[mesh.triangles[u][i]];
    }
    return pair_intersects(pt, pu);
}

SelfIntersectionReport find_self_intersections_reference(const TriangleMesh& mesh) {
    SelfIntersectionReport rep;
    rep.computed = true;
    const std::uint32_t nf = static_cast<std::uint32_t>(mesh.triangles.size());
    std::vector<std::uint32_t> tris;  // valid, non-degenerate
    for (std::uint32_t t = 0; t < nf; ++t) {
        bool ok = true;
        for (std::uint32_t v : mesh.triangles[t]) ok = ok && v < mesh.vertices.size();
        if (ok && !is_degenerate(mesh, t)) tris.push_back(t);
    }
    auto lo = [&](std::uint32_t t, int axis) {
        double m = HUGE_VAL;
        for (std::uint32_t v : mesh.triangles[t]) m = std::min(m, axis == 0 ? mesh.vertices[v].x : axis == 1 ? mesh.vertices[v].y : mesh.vertices[v].z);
        return m;
    };
    auto hi = [&](std::uint32_t t, int axis) {
        double m = -HUGE_VAL;
        for (std::uint32_t v : mesh.triangles[t]) m = std::max(m, axis == 0 ? mesh.vertices[v].x : axis == 1 ? mesh.vertices[v].y : mesh.vertices[v].z);
        return m;
    };
    for (std::size_t x = 0; x < tris.size(); ++x)
        for (std::size_t y = x + 1; y < tris.size(); ++y) {
            const std::uint32_t t = tris[x], u = tris[y];
            bool overlap = true;
            for (int axis = 0; axis < 3; ++axis)
                overlap = overlap && !(lo(t, axis) > hi(u, axis) || lo(u, axis) > hi(t, axis));
            if (!overlap) continue;
            ++rep.candidate_pairs;
            if (!triangles_intersect_reference(mesh, t, u)) continue;
            ++rep.intersecting_pairs;
            if (rep.first_pairs.size() < kReportListed) rep.first_pairs.emplace_back(t, u);
        }
    return rep;
}

}  // namespace detail
}  // namespace cmbg
