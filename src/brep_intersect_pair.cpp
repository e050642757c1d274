// brep_intersect_pair.cpp — the exact pair test of the self-intersection
// test (brep.hpp: triangles_intersect; brep_internal.hpp: corners_intersect).
//
// Corners are shared when their coordinates are equal. With T = (t0, t1, t2)
// and U = (u0, u1, u2), the signs of U's corners against T's plane and of
// T's corners against U's plane are computed once and reused by every
// sub-test (a shared corner lies in both planes: its sign is Zero without
// evaluation). Four points with one coordinate in common (all in one slice
// plane z = const, or any x / y = const plane) have orient3d exactly zero:
// also answered without evaluation, since the predicate's filter cannot
// certify a zero and would run its exact stage.
//   - no shared corner: disjoint if one triangle lies strictly on one side of
//     the other's plane; coplanar: a 2D separating-axis test (disjoint closed
//     convex polygons are strictly separated by the line of one of their
//     edges); otherwise they meet iff an edge of one meets the other;
//   - one shared corner v, T = (v, a, b), U = (v, c, d): coplanar, they meet
//     beyond v iff their angular sectors at v share a direction (both are
//     star-shaped from v and contain a neighbourhood of v in their sector;
//     two sectors of angle < pi meet iff one holds a bounding ray of the
//     other); otherwise iff segment ab meets U or segment cd meets T (T ∩ U
//     is star-shaped from v; along a ray from v the shorter of the two chords
//     ends on ab or cd inside the other triangle);
//   - a shared edge ab, T = (a, b, p), U = (a, b, q): beyond ab iff the two
//     are coplanar and p, q lie on the same side of ab;
//   - three shared corners: the same triangle twice, which counts.
// The straightforward version of the same cases is
// test/oracle/brep_intersect_reference.cpp; the tests compare the two.
#include <algorithm>
#include <cmath>
#include <utility>

#include "brep_internal.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace {

/// Whether two coordinates are equal in the sense of detail::point_same
/// (-0 == +0; a NaN equals only the same NaN bits).
bool same_coord(double a, double b) {
    return a == b || (a != a && detail::ordered_bits(a) == detail::ordered_bits(b));
}

/// Whether a and b are the same point (detail::point_same, cheaper).
bool same_point(const Point3& a, const Point3& b) {
    return same_coord(a.x, b.x) && same_coord(a.y, b.y) && same_coord(a.z, b.z);
}

/// Whether a, b, c, d share one coordinate (lie in a plane x, y or z = const),
/// which makes orient3d(a, b, c, d) exactly zero.
bool in_coordinate_plane(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    return (a.z == d.z && b.z == d.z && c.z == d.z) || (a.x == d.x && b.x == d.x && c.x == d.x) ||
           (a.y == d.y && b.y == d.y && c.y == d.y);
}

/// orient3d(a, b, c, d) as an int, Zero for four points in a coordinate plane.
int orient(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    if (in_coordinate_plane(a, b, c, d)) return 0;
    return to_int(orient3d(a, b, c, d));
}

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
    if (o1 != Sign::Zero && o1 == o2) return false;
    const Sign o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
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

/// Whether the closed segment pq meets the closed triangle u (nonzero area),
/// given op, oq = orient3d(u0, u1, u2, p / q).
bool segment_meets_triangle(const Point3& p, const Point3& q, const Point3 (&u)[3], int op, int oq) {
    if (op != 0 && op == oq) return false;
    if (op == 0 && oq == 0) return segment_meets_triangle_coplanar(p, q, u[0], u[1], u[2]);
    // The line pq leaves the plane: it passes through the closed triangle
    // iff it is not strictly on opposite sides of two of the edges.
    bool neg = false, pos = false;
    for (int k = 0; k < 3; ++k) {
        const int s = orient(p, q, u[k], u[(k + 1) % 3]);
        neg = neg || s < 0;
        pos = pos || s > 0;
        if (neg && pos) return false;
    }
    return true;
}

/// Whether the three signs are equal and nonzero (strictly one side).
bool one_side(const int (&s)[3]) { return s[0] != 0 && s[0] == s[1] && s[1] == s[2]; }

/// Whether two coplanar triangles without shared corners meet: no edge line
/// of either strictly separates them (drop = a projection keeping area).
bool coplanar_triangles_meet(const Point3 (&t)[3], const Point3 (&u)[3], int drop) {
    Point2 a[3], b[3];
    for (int i = 0; i < 3; ++i) {
        a[i] = detail::project(t[i], drop);
        b[i] = detail::project(u[i], drop);
    }
    if (orient2d(a[0], a[1], a[2]) == Sign::Negative) std::swap(a[1], a[2]);
    if (orient2d(b[0], b[1], b[2]) == Sign::Negative) std::swap(b[1], b[2]);
    // An edge of p (counter-clockwise) whose line has all of q strictly right of it.
    auto separates = [](const Point2 (&p)[3], const Point2 (&q)[3]) {
        for (int i = 0; i < 3; ++i) {
            const Point2 e0 = p[i], e1 = p[(i + 1) % 3];
            if (orient2d(e0, e1, q[0]) == Sign::Negative && orient2d(e0, e1, q[1]) == Sign::Negative &&
                orient2d(e0, e1, q[2]) == Sign::Negative)
                return true;
        }
        return false;
    };
    return !separates(a, b) && !separates(b, a);
}

/// Whether direction r - v lies in the closed sector from a - v to b - v
/// (counter-clockwise, angle < pi).
bool in_sector(Point2 v, Point2 a, Point2 b, Point2 r) {
    return orient2d(v, a, r) != Sign::Negative && orient2d(v, r, b) != Sign::Negative;
}

/// Whether coplanar T = (v, a, b) and U = (v, c, d) meet beyond v: their
/// sectors at v share a direction (drop = a projection keeping area).
bool coplanar_fans_meet(const Point3& v3, const Point3& a3, const Point3& b3, const Point3& c3,
                        const Point3& d3, int drop) {
    const Point2 v = detail::project(v3, drop);
    Point2 a = detail::project(a3, drop), b = detail::project(b3, drop);
    Point2 c = detail::project(c3, drop), d = detail::project(d3, drop);
    if (orient2d(v, a, b) == Sign::Negative) std::swap(a, b);
    if (orient2d(v, c, d) == Sign::Negative) std::swap(c, d);
    return in_sector(v, a, b, c) || in_sector(v, a, b, d) || in_sector(v, c, d, a) ||
           in_sector(v, c, d, b);
}

}  // namespace

namespace detail {

bool corners_intersect(const Point3 (&t)[3], const Point3 (&u)[3]) {
    int shared = 0, ti[3] = {-1, -1, -1}, uj[3] = {-1, -1, -1};
    bool t_shared[3] = {false, false, false}, u_shared[3] = {false, false, false};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (same_point(t[i], u[j])) {
                ti[shared] = i;
                uj[shared] = j;
                t_shared[i] = u_shared[j] = true;
                ++shared;
            }
    if (shared >= 3) return true;
    if (shared == 2) {
        const Point3& a = t[ti[0]];
        const Point3& b = t[ti[1]];
        const Point3& p = t[3 - ti[0] - ti[1]];
        const Point3& q = u[3 - uj[0] - uj[1]];
        if (orient(a, b, p, q) != 0) return false;
        const int d = good_projection(a, b, p);
        return orient2d(project(a, d), project(b, d), project(p, d)) ==
               orient2d(project(a, d), project(b, d), project(q, d));
    }
    // Signs of U's corners against T's plane (su) and of T's against U's (st).
    int su[3], st[3];
    for (int j = 0; j < 3; ++j) su[j] = u_shared[j] ? 0 : orient(t[0], t[1], t[2], u[j]);
    if (shared == 1) {
        const int i = ti[0], j = uj[0];
        const int c = (j + 1) % 3, d = (j + 2) % 3;
        if (su[c] != 0 && su[c] == su[d]) return false;
        for (int k = 0; k < 3; ++k) st[k] = t_shared[k] ? 0 : orient(u[0], u[1], u[2], t[k]);
        const int a = (i + 1) % 3, b = (i + 2) % 3;
        if (st[a] != 0 && st[a] == st[b]) return false;
        if (st[a] == 0 && st[b] == 0)  // T lies in U's plane: coplanar
            return coplanar_fans_meet(t[i], t[a], t[b], u[c], u[d], good_projection(t[0], t[1], t[2]));
        return segment_meets_triangle(t[a], t[b], u, st[a], st[b]) ||
               segment_meets_triangle(u[c], u[d], t, su[c], su[d]);
    }
    if (one_side(su)) return false;
    for (int k = 0; k < 3; ++k) st[k] = orient(u[0], u[1], u[2], t[k]);
    if (one_side(st)) return false;
    if (st[0] == 0 && st[1] == 0 && st[2] == 0)
        return coplanar_triangles_meet(t, u, good_projection(u[0], u[1], u[2]));
    for (int k = 0; k < 3; ++k) {
        if (segment_meets_triangle(t[k], t[(k + 1) % 3], u, st[k], st[(k + 1) % 3])) return true;
        if (segment_meets_triangle(u[k], u[(k + 1) % 3], t, su[k], su[(k + 1) % 3])) return true;
    }
    return false;
}

}  // namespace detail

bool triangles_intersect(const TriangleMesh& mesh, std::uint32_t t, std::uint32_t u) {
    Point3 pt[3], pu[3];
    for (int i = 0; i < 3; ++i) {
        pt[i] = mesh.vertices[mesh.triangles[t][i]];
        pu[i] = mesh.vertices[mesh.triangles[u][i]];
    }
    return detail::corners_intersect(pt, pu);
}

}  // namespace cmbg
