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
//
// Speed (the same answers): the grid prepares each triangle once per band
// (selfx::PairTriangle: corners and rounded plane minors), so a sign
// against a triangle's plane is a filtered dot product (plane_side):
// orient3d(p0, p1, p2, d) = det[p0 - d; p1 - p0; p2 - p0], expanded along
// its first row, is a sum of three terms (difference) x (difference x
// difference - difference x difference), summed left to right, each
// difference one rounded subtraction of two input coordinates: exactly the
// evaluation shape of orient3d's filter (Shewchuk's, with its rows
// translated to d), so the same forward error bound kOrient3dBound times
// the same-shaped permanent, and the same underflow guard (mass 1 + the
// multipliers' magnitudes), certify its sign; otherwise the full predicate
// decides. The shared-edge test uses it too (a, b, p is T's corners in
// some order, so orient(a, b, p, q) = +-plane_side(T, q)). The nine corner
// comparisons start with a mask of equal x keys (selfx::coord_key: integers
// equal iff the coordinates are the same in the sense of point_same).
// Where the filter is uncertain (nearly coplanar neighbours, which sliced
// meshes are full of), a projection certificate ("apart in projection"
// below) settles most pairs before the exact stage: femur500's check 1.05 G
// -> 0.56 G instructions (its exact orient3d stage 566 M -> 46 M).
#include <algorithm>
#include <cmath>
#include <utility>

#include "brep_intersect_grid.hpp"
#include "brep_internal.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace {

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

/// The corners i and j of mask bit k = 3 i + j.
constexpr int kRow[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2}, kColumn[9] = {0, 1, 2, 0, 1, 2, 0, 1, 2};

/// Bit 3 i + j set when t.p[i] and u.p[j] are the same point (point_same):
/// equal x keys first, then y and z.
unsigned shared_mask(const detail::selfx::PairTriangle& t, const detail::selfx::PairTriangle& u) {
    // Written out: compilers keep the double loop rolled.
    const std::uint64_t t0 = t.xkey[0], t1 = t.xkey[1], t2 = t.xkey[2];
    const std::uint64_t u0 = u.xkey[0], u1 = u.xkey[1], u2 = u.xkey[2];
    unsigned m = static_cast<unsigned>(t0 == u0) | static_cast<unsigned>(t0 == u1) << 1 |
                 static_cast<unsigned>(t0 == u2) << 2 | static_cast<unsigned>(t1 == u0) << 3 |
                 static_cast<unsigned>(t1 == u1) << 4 | static_cast<unsigned>(t1 == u2) << 5 |
                 static_cast<unsigned>(t2 == u0) << 6 | static_cast<unsigned>(t2 == u1) << 7 |
                 static_cast<unsigned>(t2 == u2) << 8;
    using detail::selfx::coord_key;
    const bool nan = t.nan || u.nan;  // without NaNs, == is point_same's equality
    for (unsigned bits = m; bits != 0; bits &= bits - 1) {
        const int k = __builtin_ctz(bits);
        const Point3 &a = t.p[kRow[k]], &b = u.p[kColumn[k]];
        const bool same = nan ? coord_key(a.y) == coord_key(b.y) && coord_key(a.z) == coord_key(b.z)
                              : a.y == b.y && a.z == b.z;
        if (!same) m &= ~(1u << k);
    }
    return m;
}

}  // namespace

namespace detail::selfx {

void prepare_pair_triangle(const Point3& a, const Point3& b, const Point3& c, PairTriangle& t) {
    t.p[0] = a;
    t.p[1] = b;
    t.p[2] = c;
    const double e1x = b.x - a.x, e1y = b.y - a.y, e1z = b.z - a.z;
    const double e2x = c.x - a.x, e2y = c.y - a.y, e2z = c.z - a.z;
    const double yz = e1y * e2z, zy = e1z * e2y;
    const double zx = e1z * e2x, xz = e1x * e2z;
    const double xy = e1x * e2y, yx = e1y * e2x;
    t.n[0] = yz - zy;
    t.n[1] = zx - xz;
    t.n[2] = xy - yx;
    t.perm[0] = std::fabs(yz) + std::fabs(zy);
    t.perm[1] = std::fabs(zx) + std::fabs(xz);
    t.perm[2] = std::fabs(xy) + std::fabs(yx);
    t.xkey[0] = coord_key(a.x);
    t.xkey[1] = coord_key(b.x);
    t.xkey[2] = coord_key(c.x);
    t.nan = a.x != a.x || a.y != a.y || a.z != a.z || b.x != b.x || b.y != b.y || b.z != b.z || c.x != c.x ||
            c.y != c.y || c.z != c.z;
}

PairTriangle make_pair_triangle(const Point3& a, const Point3& b, const Point3& c) {
    PairTriangle t;
    prepare_pair_triangle(a, b, c, t);
    return t;
}

namespace {

/// plane_side when the filter cannot tell: the full predicate (kept out of
/// line, so that the filter inlines small).
[[gnu::noinline]] int plane_side_exact(const PairTriangle& t, const Point3& d) {
    return orient(t.p[0], t.p[1], t.p[2], d);
}

/// The filter of plane_side: true (and out set) when its sign is certain.
inline bool side_filter(const PairTriangle& t, const Point3& d, int& out) {
    const double wx = t.p[0].x - d.x, wy = t.p[0].y - d.y, wz = t.p[0].z - d.z;
    const double det = wx * t.n[0] + wy * t.n[1] + wz * t.n[2];
    const double ax = std::fabs(wx), ay = std::fabs(wy), az = std::fabs(wz);
    const double permanent = t.perm[0] * ax + t.perm[1] * ay + t.perm[2] * az;
    Sign s;
    // Underflow as in orient3d: 3 final products, 6 minor products times
    // their multiplier's magnitude.
    if (!detail::filter_sign(det, permanent, detail::kOrient3dBound, 1.0 + (ax + ay + az), s)) return false;
    out = to_int(s);
    return true;
}

/// plane_side, inlined into the pair test.
inline int side(const PairTriangle& t, const Point3& d) {
    int s;
    return side_filter(t, d, s) ? s : plane_side_exact(t, d);
}

// ---- apart in projection --------------------------------------------------
//
// When a plane side is uncertain (a sliced mesh gives many nearly coplanar
// neighbours, and exactly coplanar ones: femur500, 318k exact orient3d
// calls), a cheaper certificate often settles the pair first: projected on
// a coordinate plane in which T keeps its area, the projection is one to one
// on T's plane, so a point of T and U projects to a point of T' and U'. If
// T' and U' meet only where the shared corners project, T and U meet only
// there too, and the pair is disjoint beyond its shared corners whatever the
// plane sides are. Only ever a "no": when the projections overlap, the
// exact plane sides decide as before (the same answers, the oracle's).

/// Whether the projections of T = (t[0], t[1], t[2]) and U (no shared
/// corners) are disjoint, certainly.
bool apart_in_projection(const PairTriangle& tt, const PairTriangle& uu) {
    if (tt.nan || uu.nan) return false;
    const int drop = good_projection(tt.p[0], tt.p[1], tt.p[2]);
    return drop >= 0 && !coplanar_triangles_meet(tt.p, uu.p, drop);
}

/// Whether T = (v, a, b) and U = (v, c, d) project, in a projection keeping
/// both areas, to triangles whose sectors at v share no direction (no
/// NaN among the corners: `nan` is either triangle's flag).
bool fans_apart_in_projection(const Point3& v, const Point3& a, const Point3& b, const Point3& c,
                              const Point3& d, bool nan) {
    if (nan) return false;
    const int drop = good_projection(v, a, b);
    if (drop < 0) return false;
    if (orient2d(project(v, drop), project(c, drop), project(d, drop)) == Sign::Zero) return false;
    return !coplanar_fans_meet(v, a, b, c, d, drop);
}

/// Whether the triangle of shared edge t[i0] t[i1] and third corner p and
/// U's third corner q project, with T's area kept, to opposite sides of the
/// edge (then they cannot lie on one side of it in a common plane).
bool edge_apart_in_projection(const PairTriangle& tt, const PairTriangle& uu, int i0, int i1,
                              const Point3& q) {
    if (tt.nan || uu.nan) return false;
    const Point3& a = tt.p[i0];
    const Point3& b = tt.p[i1];
    const Point3& p = tt.p[3 - i0 - i1];
    const int drop = good_projection(a, b, p);
    if (drop < 0) return false;
    const Point2 a2 = project(a, drop), b2 = project(b, drop);
    const int sp = to_int(orient2d(a2, b2, project(p, drop)));
    const int sq = to_int(orient2d(a2, b2, project(q, drop)));
    return sp * sq < 0;
}

/// The signs sc, sd of corners c, d of one triangle against the plane of
/// the other, `plane` = (v, a, b), the two sharing corner v; true when that
/// settles the pair as disjoint beyond v: c and d strictly on one side, or,
/// where a filtered sign is uncertain, the two fans apart in projection
/// (before any exact sign is computed).
bool fan_sides_apart(const PairTriangle& plane, const Point3& v, const Point3& a, const Point3& b,
                     const Point3& c, const Point3& d, bool nan, int& sc, int& sd) {
    sc = sd = 0;
    const bool known_c = side_filter(plane, c, sc), known_d = side_filter(plane, d, sd);
    if (!(known_c && known_d)) {
        if (fans_apart_in_projection(v, a, b, c, d, nan)) return true;
        if (!known_c) sc = plane_side_exact(plane, c);
        if (!known_d) sd = plane_side_exact(plane, d);
    }
    return sc != 0 && sc == sd;
}

/// Corner i + 1 and i + 2 (mod 3).
constexpr int kNext[3] = {1, 2, 0}, kPrev[3] = {2, 0, 1};

/// The pair test with one shared corner t[i] = u[j] (T = (v, a, b), U = (v,
/// c, d)), su_c and su_d the signs of c and d against T's plane, not both
/// strictly on one side.
[[gnu::noinline]] bool shared_corner_meet(const PairTriangle& tt, const PairTriangle& uu, int i, int j, int su_c,
                                          int su_d) {
    const Point3(&t)[3] = tt.p;
    const Point3(&u)[3] = uu.p;
    const int a = kNext[i], b = kPrev[i], c = kNext[j], d = kPrev[j];
    int st_a, st_b;
    if (fan_sides_apart(uu, u[j], u[c], u[d], t[a], t[b], tt.nan || uu.nan, st_a, st_b)) return false;
    if (st_a == 0 && st_b == 0)  // T lies in U's plane: coplanar
        return coplanar_fans_meet(t[i], t[a], t[b], u[c], u[d], good_projection(t[0], t[1], t[2]));
    return segment_meets_triangle(t[a], t[b], u, st_a, st_b) || segment_meets_triangle(u[c], u[d], t, su_c, su_d);
}

/// The pair test with a shared edge t[i0] t[i1] = u[j0] u[j1] and the other
/// corners coplanar: they meet beyond it iff p and q lie on one side of it.
[[gnu::noinline]] bool shared_edge_meet(const PairTriangle& tt, const PairTriangle& uu, int i0, int i1, int j0,
                                        int j1) {
    const Point3& a = tt.p[i0];
    const Point3& b = tt.p[i1];
    const Point3& p = tt.p[3 - i0 - i1];
    const Point3& q = uu.p[3 - j0 - j1];
    const int d = good_projection(a, b, p);
    return orient2d(project(a, d), project(b, d), project(p, d)) == orient2d(project(a, d), project(b, d), project(q, d));
}

/// The pair test without shared corners.
[[gnu::noinline]] bool separate_corners_meet(const PairTriangle& tt, const PairTriangle& uu) {
    const Point3(&t)[3] = tt.p;
    const Point3(&u)[3] = uu.p;
    // Signs of U's corners against T's plane (su) and of T's against U's (st).
    // Filtered signs first; the exact stage only for the uncertain ones, and
    // only once the projection certificate has not settled the pair.
    int su[3], st[3];
    bool ku[3], kt[3];
    for (int j = 0; j < 3; ++j) ku[j] = side_filter(tt, u[j], su[j]);
    const bool known_u = ku[0] && ku[1] && ku[2];
    if (known_u && one_side(su)) return false;
    for (int k = 0; k < 3; ++k) kt[k] = side_filter(uu, t[k], st[k]);
    const bool known_t = kt[0] && kt[1] && kt[2];
    if (known_t && one_side(st)) return false;
    if (!(known_u && known_t)) {
        if (apart_in_projection(tt, uu)) return false;
        for (int j = 0; j < 3; ++j)
            if (!ku[j]) su[j] = plane_side_exact(tt, u[j]);
        if (one_side(su)) return false;
        for (int k = 0; k < 3; ++k)
            if (!kt[k]) st[k] = plane_side_exact(uu, t[k]);
        if (one_side(st)) return false;
    }
    if (st[0] == 0 && st[1] == 0 && st[2] == 0)
        return coplanar_triangles_meet(t, u, good_projection(u[0], u[1], u[2]));
    for (int k = 0; k < 3; ++k) {
        if (segment_meets_triangle(t[k], t[kNext[k]], u, st[k], st[kNext[k]])) return true;
        if (segment_meets_triangle(u[k], u[kNext[k]], t, su[k], su[kNext[k]])) return true;
    }
    return false;
}

}  // namespace

int plane_side(const PairTriangle& t, const Point3& d) { return side(t, d); }

bool pair_intersect(const PairTriangle& tt, const PairTriangle& uu) {
    const unsigned m = shared_mask(tt, uu);  // bits (i, j) ascending
    if (m == 0) return separate_corners_meet(tt, uu);
    const int k0 = __builtin_ctz(m);
    const unsigned rest = m & (m - 1);
    if (rest == 0) {  // one shared corner: the cheap exit first
        const int i = kRow[k0], j = kColumn[k0];
        int su_c, su_d;
        if (fan_sides_apart(tt, tt.p[i], tt.p[kNext[i]], tt.p[kPrev[i]], uu.p[kNext[j]], uu.p[kPrev[j]],
                            tt.nan || uu.nan, su_c, su_d))
            return false;
        return shared_corner_meet(tt, uu, i, j, su_c, su_d);
    }
    if ((rest & (rest - 1)) != 0) return true;  // the same triangle twice
    const int k1 = __builtin_ctz(rest);
    const int j0 = kColumn[k0], j1 = kColumn[k1];
    const Point3& q = uu.p[3 - j0 - j1];
    int sq = 0;  // = +-orient(a, b, p, q)
    if (!side_filter(tt, q, sq)) {
        if (edge_apart_in_projection(tt, uu, kRow[k0], kRow[k1], q)) return false;
        sq = plane_side_exact(tt, q);
    }
    if (sq != 0) return false;
    return shared_edge_meet(tt, uu, kRow[k0], kRow[k1], j0, j1);
}

}  // namespace detail::selfx

namespace detail {

bool corners_intersect(const Point3 (&t)[3], const Point3 (&u)[3]) {
    return selfx::pair_intersect(selfx::make_pair_triangle(t[0], t[1], t[2]),
                                 selfx::make_pair_triangle(u[0], u[1], u[2]));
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
