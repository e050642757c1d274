// bg_tetra.cpp — the slab tetrahedra of BG (bg.hpp): gift-wrapping across
// faces over candidates taken from the two 2D triangulations.
//
//   a face with two lower vertices p1 p2 (a lower edge e) and one upper q:
//
//        upper plane   ... q' --- q --- q'' ...     candidates: DT(upper)
//                             \   |   /               neighbours of q (T12)
//        lower plane    p3 --- p1===p2 --- p4       and the apexes p3, p4 of
//                                                     the triangles at e (T1)
//
// The candidate on the far side of the face whose sphere through the face
// contains no other candidate (insphere_sos) is the neighbour tetrahedron.
//
// Cost (callgrind, see bench/README.md). Each decision is the one the first
// builder (test/oracle/bg_tetra_reference.cpp, the tests' oracle) makes on
// the same face, but:
//   - which side of a face a point lies on is orient3d of lifted points
//     whose z are 0 or 1; it equals the sign of the 2D cross product
//     (p2 - p1) x (v - r), r the face's point in v's plane (the plane of the
//     face meets each slice plane in a line parallel to p1p2). That sign is
//     filtered with orient2d's error bound (the same evaluation order: four
//     rounded differences, two products, one subtraction) and falls back to
//     orient3d's exact stage. The side of the face's own opposite vertex
//     follows from the positive orientation of the tetrahedron (no call);
//   - insphere on the lifted points (z = 0 or 1, three on one plane and two
//     on the other in every call) is a difference of two 2D incircle
//     determinants: lifted_insphere_sos (bg_internal.hpp) filters that with
//     its own error bound, 18 products instead of 40, and leaves everything
//     else to insphere_sos (265 -> ~90 instructions per call);
//   - while a wrap's best candidate is still the same-plane apex (two
//     thirds of the insphere calls), every comparison is against the one
//     sphere through the face and the apex: LiftedSphereFilter computes its
//     terms once and each candidate costs only its own (the same rounded
//     values, so the same decisions; build_slab_tetrahedra 1.37 -> 1.16 G
//     instructions on syn0);
//   - lifted coordinates and ranks are flat arrays built once;
//   - a T12 is found by the chain of T12 over its lower edge (flat arrays,
//     a few entries) instead of a hash map keyed by the edge pair;
//   - the builder renumbers each slice's vertices in the order they first
//     appear in its triangle array (which the Delaunay kernel leaves in
//     roughly spatial order) and maps the tetrahedra back at the end: with
//     the caller's order (random in the bench) nearly every vertex access of
//     the growing front missed the caches, and the build grew as n^1.4 from
//     10^5 to 10^6 points per slice although its instruction count is linear;
//   - faces are wrapped depth first (newest tetrahedron first), so that
//     consecutive wraps touch neighbouring memory; breadth first (the first
//     builder) jumps around a growing ring of open faces.
//   - a face whose far tetrahedron was already made from another of its
//     faces (about 40% of the wraps) is linked without any predicate.
// Measured at 10^6 uniform points per slice: 16 s -> 4.2-4.8 s, 3.0-3.2x
// the time of the two 2D triangulations; 1.9x their instructions at 10^4
// (bench/bench_bg, bench/README.md).
#include <algorithm>
#include <cassert>

#include "bg_internal.hpp"
#include "delaunay_kernel.hpp"  // advise_huge_pages

namespace cmbg {
namespace {

/// Reservation hint: tetrahedra per point of a slab (measured 3.27 on
/// uniform random points; a little more avoids one reallocation).
constexpr std::size_t kTetsPerPoint = 4;

inline std::uint32_t next_he(std::uint32_t e) { return e % 3 == 2 ? e - 2 : e + 1; }
inline std::uint32_t prev_he(std::uint32_t e) { return e % 3 == 0 ? e + 2 : e - 1; }

/// The representative of an undirected edge: the smaller of a halfedge and its twin.
inline std::uint32_t canonical(const SliceTriangulation& t, std::uint32_t e) {
    const std::uint32_t tw = t.halfedges[e];
    return tw == kNone ? e : std::min(e, tw);
}

/// Sign of the cross product (b - a) x (d - c), exactly: orient3d of a, b
/// lifted to z = 0 and c, d lifted to z = 1 (expand its determinant along
/// the z column). Filter: orient2d's, valid for this evaluation order;
/// first its bound for the slab's box (box_err: BoxFilter's orient2d_err,
/// the same two products of two differences).
inline Sign cross_sign(Point2 a, Point2 b, Point2 c, Point2 d, double box_err,
                       PredicateCounters* counters) {
    const double left = (b.x - a.x) * (d.y - c.y);
    const double right = (b.y - a.y) * (d.x - c.x);
    const double det = left - right;
    if (det > box_err || -det > box_err) {
        ++counters->orient3d_calls;
        return det > 0 ? Sign::Positive : Sign::Negative;
    }
    const double permanent = std::fabs(left) + std::fabs(right);
    ++counters->orient3d_calls;
    Sign s;
    // Underflow: two products, each multiplied by 1 (as in orient2d).
    if (detail::filter_sign(det, permanent, detail::kOrient2dBound, 1.0, s)) return s;
    ++counters->orient3d_exact;
    return detail::orient3d_exact({a.x, a.y, 0.0}, {b.x, b.y, 0.0}, {c.x, c.y, 1.0},
                                  {d.x, d.y, 1.0});
}

/// One slice renumbered for locality: local vertex ids in the order of
/// first appearance in the triangle array (halfedge and triangle indices
/// unchanged).
struct LocalSlice {
    std::vector<std::uint32_t> triangles;  ///< as SliceTriangulation::triangles, local ids
    std::vector<std::uint32_t> global;     ///< local id -> the caller's vertex id

    explicit LocalSlice(const SliceTriangulation& t) {
        std::vector<std::uint32_t> local(t.points.size(), kNone);
        global.reserve(t.points.size());
        triangles.resize(t.triangles.size());
        for (std::size_t e = 0; e < t.triangles.size(); ++e) {
            const std::uint32_t g = t.triangles[e];
            if (local[g] == kNone) {
                local[g] = static_cast<std::uint32_t>(global.size());
                global.push_back(g);
            }
            triangles[e] = local[g];
        }
        // Points on no triangle (merged duplicates) last, so that every id has a slot.
        for (std::uint32_t g = 0; g < t.points.size(); ++g)
            if (local[g] == kNone) {
                local[g] = static_cast<std::uint32_t>(global.size());
                global.push_back(g);
            }
    }
};

/// Vertex neighbours of a triangulation in compressed rows, each with the
/// halfedge that joins them (either direction).
struct Adjacency {
    std::vector<std::uint32_t> start;     ///< size n+1
    std::vector<std::uint32_t> neighbor;  ///< neighbour vertex
    std::vector<std::uint32_t> edge;      ///< a halfedge between the two

    Adjacency(const std::vector<std::uint32_t>& triangles,
              const std::vector<std::uint32_t>& halfedges, std::size_t n) {
        start.assign(n + 1, 0);
        auto each = [&](auto&& f) {
            for (std::uint32_t e = 0; e < triangles.size(); ++e) {
                const std::uint32_t a = triangles[e], b = triangles[next_he(e)];
                f(a, b, e);
                if (halfedges[e] == kNone) f(b, a, e);  // hull edge: the other direction too
            }
        };
        each([&](std::uint32_t a, std::uint32_t, std::uint32_t) { ++start[a + 1]; });
        for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
        neighbor.resize(start[n]);
        edge.resize(start[n]);
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        each([&](std::uint32_t a, std::uint32_t b, std::uint32_t e) {
            neighbor[fill[a]] = b;
            edge[fill[a]++] = e;
        });
    }
};

/// The halfedge of triangle tri joining a and b (in either direction).
std::uint32_t edge_in_triangle(const std::vector<std::uint32_t>& triangles, std::uint32_t tri,
                               std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t e = 3 * tri; e < 3 * tri + 3; ++e) {
        const std::uint32_t u = triangles[e], v = triangles[next_he(e)];
        if ((u == a && v == b) || (u == b && v == a)) return e;
    }
    assert(false && "edge not in triangle");
    return kNone;
}

class SlabBuilder {
public:
    SlabBuilder(const SliceTriangulation& lower, const SliceTriangulation& upper)
        : lo_(lower), hi_(upper), nlo_(static_cast<std::uint32_t>(lower.points.size())),
          loc_lo_(lower), loc_hi_(upper),
          adj_lo_(loc_lo_.triangles, lower.halfedges, lower.points.size()),
          adj_hi_(loc_hi_.triangles, upper.halfedges, upper.points.size()) {
        std::uint32_t rank_offset = 0;
        for (std::uint32_t r : lower.rank) rank_offset = std::max(rank_offset, r + 1);
        const std::size_t nv = lower.points.size() + upper.points.size();
        p_.reserve(nv);
        rank_.reserve(nv);
        detail::advise_huge_pages(p_);
        for (std::uint32_t g : loc_lo_.global) {
            p_.push_back({lower.points[g].x, lower.points[g].y, 0.0});
            rank_.push_back(lower.rank[g]);
        }
        for (std::uint32_t g : loc_hi_.global) {
            p_.push_back({upper.points[g].x, upper.points[g].y, 1.0});
            rank_.push_back(rank_offset + upper.rank[g]);
        }
        // Static filter bounds for the slab's points (projected: both slices).
        Box2 box;
        for (const Point3& q : p_) box.add(Point2{q.x, q.y});
        detail::BoxFilter f;
        f.set(box);
        cross_err_ = f.orient2d_err;
        sphere_err_ = detail::lifted_insphere_box_err(box);
    }

    SlabTetrahedra run() {
        out_.t1_of_lower.assign(lo_.triangles.size() / 3, kNone);
        out_.t2_of_upper.assign(hi_.triangles.size() / 3, kNone);
        t12_head_.assign(lo_.triangles.size(), kNone);
        t12_head_hi_.assign(hi_.triangles.size(), kNone);
        // A slab of n + m points has about 3.3 (n + m) tetrahedra, half of them T12.
        const std::size_t points = lo_.points.size() + hi_.points.size();
        out_.tets.reserve(points * kTetsPerPoint);
        t12_next_.reserve(points * kTetsPerPoint);
        t12_next_hi_.reserve(points * kTetsPerPoint);
        detail::advise_huge_pages(out_.tets);
        detail::advise_huge_pages(t12_next_);
        detail::advise_huge_pages(t12_next_hi_);
        seed();
        // Depth first (newest tetrahedron first): consecutive wraps stay next
        // to each other, where breadth first jumps around a growing ring.
        std::vector<std::uint32_t> open_tets{0};  // tetrahedra whose faces are not all linked yet
        while (!open_tets.empty()) {
            const std::uint32_t i = open_tets.back();
            open_tets.pop_back();
            for (int f = 0; f < 4; ++f) {
                if (out_.tets[i].nbr[f] != kNone) continue;
                const std::size_t before = out_.tets.size();
                wrap(i, f);
                if (out_.tets.size() > before) open_tets.push_back(static_cast<std::uint32_t>(before));
            }
        }
        // Back to the caller's vertex ids.
        for (SlabTet& t : out_.tets)
            for (std::uint32_t& v : t.v)
                v = lower(v) ? loc_lo_.global[v] : nlo_ + loc_hi_.global[v - nlo_];
        return std::move(out_);
    }

private:
    bool lower(std::uint32_t v) const { return v < nlo_; }
    Point2 xy(std::uint32_t v) const { return {p_[v].x, p_[v].y}; }
    Sign orient(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        return orient3d(p_[a], p_[b], p_[c], p_[d], &out_.counters);
    }
    /// Is e inside the sphere through a, b, c, d (positively oriented)?
    /// pattern: bit i set iff the i-th argument is a lower vertex (the
    /// callers know it from the face; a wrong one would make the filter
    /// decide a wrong sign, so it is asserted: five comparisons).
    bool inside(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                std::uint32_t e, unsigned pattern) {
        assert(pattern == ((lower(a) ? 1u : 0u) | (lower(b) ? 2u : 0u) | (lower(c) ? 4u : 0u) |
                           (lower(d) ? 8u : 0u) | (lower(e) ? 16u : 0u)));
        return detail::lifted_insphere_sos(p_[a], p_[b], p_[c], p_[d], p_[e], rank_[a], rank_[b],
                                           rank_[c], rank_[d], rank_[e], pattern,
                                           &out_.counters, sphere_err_) == Sign::Positive;
    }

    /// The filter of inside(a, b, c, d, v) for every v in the two-point
    /// plane of the five (pattern as inside()'s, v's bit included): the
    /// terms of a, b, c, d computed once (LiftedSphereFilter).
    detail::LiftedSphereFilter sphere_of(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                                         std::uint32_t d, unsigned pattern) const {
        const std::uint32_t arg[4] = {a, b, c, d};
        const detail::LiftedInsphereCase& k = detail::kLiftedInsphere.entry[pattern & 31u];
        assert(k.sign != 0 && k.pos[3] == 4);  // a 3 + 2 split, v the second minority point
        return detail::LiftedSphereFilter(p_[arg[k.pos[0]]], p_[arg[k.pos[1]]], p_[arg[k.pos[2]]],
                                          p_[arg[k.pos[4]]], k.sign, sphere_err_);
    }
    /// inside(a, b, c, d, v) with sphere = sphere_of(a, b, c, d, ..): the
    /// same decision (the exact stage when the filter is uncertain).
    bool inside_sphere(const detail::LiftedSphereFilter& sphere, std::uint32_t a, std::uint32_t b,
                       std::uint32_t c, std::uint32_t d, std::uint32_t v) {
        Sign s;
        if (sphere.sign(p_[v], s)) {
            ++out_.counters.insphere_calls;
            return s == Sign::Positive;
        }
        return insphere_sos(p_[a], p_[b], p_[c], p_[d], p_[v], rank_[a], rank_[b], rank_[c],
                            rank_[d], rank_[v], &out_.counters) == Sign::Positive;
    }

    /// Appends a tetrahedron (and its empty T12 chain link).
    std::uint32_t add(const SlabTet& t) {
        const auto j = static_cast<std::uint32_t>(out_.tets.size());
        out_.tets.push_back(t);
        t12_next_.push_back(kNone);
        t12_next_hi_.push_back(kNone);
        return j;
    }

    /// The first tetrahedron: lower triangle 0 and the upper point nearest
    /// its circumcenter, found by a greedy walk over DT(upper).
    void seed() {
        const std::uint32_t a = loc_lo_.triangles[0], b = loc_lo_.triangles[1],
                            c = loc_lo_.triangles[2];
        // (b, a, c) is positively oriented with any point above the lower plane.
        // The walk starts at the caller's upper vertex 0 (as the reference builder).
        std::uint32_t q = nlo_ + loc_hi_.triangles[0];
        for (std::uint32_t l = 0; l < loc_hi_.global.size(); ++l)
            if (loc_hi_.global[l] == 0) q = nlo_ + l;
        for (bool moved = true; moved;) {
            moved = false;
            const std::uint32_t ql = q - nlo_;
            for (std::uint32_t k = adj_hi_.start[ql]; k < adj_hi_.start[ql + 1]; ++k) {
                const std::uint32_t cand = nlo_ + adj_hi_.neighbor[k];
                if (inside(b, a, c, q, cand, 7u)) {  // three lower, two upper
                    q = cand;
                    moved = true;
                    break;
                }
            }
        }
        SlabTet t;
        t.v = {b, a, c, q};
        t.nbr = {kNone, kNone, kNone, kNone};
        t.kind = TetKind::T1;
        t.lower = 0;
        assert(orient(b, a, c, q) == Sign::Positive);
        out_.t1_of_lower[0] = 0;
        add(t);
    }

    /// The T12 over canonical lower edge el and canonical upper edge eu, or kNone.
    std::uint32_t find_t12(std::uint32_t el, std::uint32_t eu) const {
        for (std::uint32_t j = t12_head_[el]; j != kNone; j = t12_next_[j])
            if (out_.tets[j].upper == eu) return j;
        return kNone;
    }

    /// A tetrahedron other than i that already holds the face made of the
    /// edge he of the same-plane slice and vertex single, or kNone. In a
    /// triangulation a face has at most two tetrahedra, so it is the one
    /// across: a T1 / T2 over a triangle at he with apex single, or a T12
    /// over he's edge and an edge at single (chains per lower / upper edge).
    std::uint32_t existing(std::uint32_t i, bool two_lower, std::uint32_t he,
                           std::uint32_t single) const {
        const SliceTriangulation& same = two_lower ? lo_ : hi_;
        const std::vector<std::uint32_t>& carrier = two_lower ? out_.t1_of_lower : out_.t2_of_upper;
        auto holds = [&](std::uint32_t j) {
            const auto& v = out_.tets[j].v;
            return j != i && (v[0] == single || v[1] == single || v[2] == single || v[3] == single);
        };
        for (std::uint32_t e : {he, same.halfedges[he]}) {
            if (e == kNone) continue;
            const std::uint32_t j = carrier[e / 3];
            if (j != kNone && holds(j)) return j;
        }
        const std::uint32_t c = canonical(same, he);
        const std::vector<std::uint32_t>& head = two_lower ? t12_head_ : t12_head_hi_;
        const std::vector<std::uint32_t>& next = two_lower ? t12_next_ : t12_next_hi_;
        for (std::uint32_t j = head[c]; j != kNone; j = next[j])
            if (holds(j)) return j;
        return kNone;
    }

    /// Finds (or creates) the tetrahedron across face f of tetrahedron i.
    void wrap(std::uint32_t i, int f) {
        const SlabTet t = out_.tets[i];
        std::uint32_t face[3];
        int nf = 0, nlower = 0;
        for (int k = 0; k < 4; ++k)
            if (k != f) {
                face[nf++] = t.v[k];
                nlower += lower(t.v[k]) ? 1 : 0;
            }
        if (nlower == 3 || nlower == 0) return;  // floor or ceiling: a slice plane
        const bool two_lower = nlower == 2;
        // The face's edge in its plane (pair) and its single vertex on the other plane.
        std::uint32_t pair[2], single = kNone;
        int np = 0;
        for (std::uint32_t v : face) {
            if (lower(v) == two_lower)
                pair[np++] = v;
            else
                single = v;
        }
        const SliceTriangulation& same = two_lower ? lo_ : hi_;
        const std::vector<std::uint32_t>& same_tri = two_lower ? loc_lo_.triangles : loc_hi_.triangles;
        const Adjacency& other_adj = two_lower ? adj_hi_ : adj_lo_;
        const std::uint32_t same_off = two_lower ? 0 : nlo_, other_off = two_lower ? nlo_ : 0;
        const std::uint32_t he = plane_edge(t, pair[0] - same_off, pair[1] - same_off, two_lower);
        // Made already from another of its faces (about 40% of the wraps):
        // just link, no predicate.
        const std::uint32_t known = existing(i, two_lower, he, single);
        if (known != kNone) {
            link(known, i);
            out_.tets[i].nbr[f] = known;
            return;
        }

        // Orient the face so that the far side is positive. The face opposite
        // v[f] in index order is positively oriented with v[f] (orient3d > 0)
        // exactly when f is odd (kOutwardFace lists it as an even permutation
        // of that order for odd f, an odd one for even f).
        std::uint32_t g0 = face[0], g1 = face[1];
        const std::uint32_t g2 = face[2];
        if (f % 2 == 1) std::swap(g0, g1);

        // Sides within the slice planes: the face's plane meets the plane of
        // its edge in the line of he (tail -> head) and the other plane in
        // the parallel line through single; one side of both lines is far.
        const std::uint32_t tail = same_off + same_tri[he];
        const std::uint32_t head = same_off + same_tri[next_he(he)];
        const Point2 pt = xy(tail), ph = xy(head), ps = xy(single);
        const std::uint32_t x = t.v[f];
        // near: +1 when the tetrahedron's own vertex x is left of the line.
        int near = 1;  // T1 / T2: x is the apex of he's own triangle, left of he
        if (t.kind == TetKind::T12) near = to_int(cross_sign(pt, ph, ps, xy(x), cross_err_, &out_.counters));
        assert(near != 0);

        std::uint32_t best = kNone, best_ref = kNone;
        bool best_same = false;
        // Same-plane candidates: the apex of he's triangle lies left of he,
        // the apex across it right; exactly one of them is on the far side.
        // It is the first candidate: no comparison.
        const std::uint32_t far_he = near > 0 ? same.halfedges[he] : he;
        if (far_he != kNone) {
            const std::uint32_t apex = same_off + same_tri[prev_he(far_he)];
            assert(apex != x);
            best = apex;
            best_ref = far_he / 3;
            best_same = true;
        }
        // Other-plane candidates: neighbours of single strictly on the far
        // side, each against the best so far. Lower / upper pattern of
        // inside()'s arguments (g0, g1, g2, best, v): the face's, best's
        // (a same-plane vertex is lower when the face's edge is) and v's.
        const unsigned face_bits = (lower(g0) ? 1u : 0u) | (lower(g1) ? 2u : 0u) | (lower(g2) ? 4u : 0u);
        const unsigned v_bit = two_lower ? 0u : 16u;
        const std::uint32_t sl = single - other_off;
        const Sign far_sign = near > 0 ? Sign::Negative : Sign::Positive;
        // While the best is the apex, every comparison is against one sphere
        // (the face's and the apex's), v in the two-point plane: its filter
        // terms once. The best never goes back to the apex plane.
        detail::LiftedSphereFilter apex_sphere;
        if (best_same) apex_sphere = sphere_of(g0, g1, g2, best, face_bits | (two_lower ? 8u : 0u) | v_bit);
        for (std::uint32_t k = other_adj.start[sl]; k < other_adj.start[sl + 1]; ++k) {
            const std::uint32_t v = other_off + other_adj.neighbor[k];
            if (v == x) continue;
            const Sign side = cross_sign(pt, ph, ps, xy(v), cross_err_, &out_.counters);
            if (side != far_sign) continue;
            const unsigned bits = face_bits | (best_same == two_lower ? 8u : 0u) | v_bit;
            if (best == kNone ||
                (best_same ? inside_sphere(apex_sphere, g0, g1, g2, best, v)
                           : inside(g0, g1, g2, best, v, bits))) {
                best = v;
                best_ref = other_adj.edge[k];
                best_same = false;
            }
        }
        if (best == kNone) return;  // a convex-hull face

        SlabTet n;
        n.v = {g0, g1, g2, best};
        n.nbr = {kNone, kNone, kNone, kNone};
        std::uint32_t j = kNone;
        std::uint32_t* slot = nullptr;
        if (best_same) {
            n.kind = two_lower ? TetKind::T1 : TetKind::T2;
            (two_lower ? n.lower : n.upper) = best_ref;
            slot = two_lower ? &out_.t1_of_lower[best_ref] : &out_.t2_of_upper[best_ref];
            j = *slot;
        } else {
            n.kind = TetKind::T12;
            const std::uint32_t same_edge = canonical(same, he);
            const std::uint32_t other_edge = canonical(two_lower ? hi_ : lo_, best_ref);
            n.lower = two_lower ? same_edge : other_edge;
            n.upper = two_lower ? other_edge : same_edge;
            j = find_t12(n.lower, n.upper);
        }
        if (j == kNone) {
            n.nbr[3] = i;
            j = add(n);
            if (best_same) {
                *(two_lower ? &out_.t1_of_lower[best_ref] : &out_.t2_of_upper[best_ref]) = j;
            } else {
                t12_next_[j] = t12_head_[n.lower];
                t12_head_[n.lower] = j;
                t12_next_hi_[j] = t12_head_hi_[n.upper];
                t12_head_hi_[n.upper] = j;
            }
        } else {
            link(j, i);
        }
        out_.tets[i].nbr[f] = j;
    }

    /// Records i as the neighbour of tetrahedron j across their shared face:
    /// the face of j opposite its one vertex that i does not have.
    void link(std::uint32_t j, std::uint32_t i) {
        const SlabTet& ti = out_.tets[i];
        SlabTet& tj = out_.tets[j];
        for (int k = 0; k < 4; ++k) {
            if (std::find(ti.v.begin(), ti.v.end(), tj.v[k]) == ti.v.end()) {
                assert(tj.nbr[k] == kNone || tj.nbr[k] == i);
                tj.nbr[k] = i;
                return;
            }
        }
        assert(false && "tetrahedra do not share a face");
    }

    /// The halfedge of the same-plane triangulation joining a and b, read
    /// from the tetrahedron's own references (no search).
    std::uint32_t plane_edge(const SlabTet& t, std::uint32_t a, std::uint32_t b,
                             bool is_lower) const {
        const std::vector<std::uint32_t>& tri = is_lower ? loc_lo_.triangles : loc_hi_.triangles;
        if (t.kind == TetKind::T12) return is_lower ? t.lower : t.upper;
        return edge_in_triangle(tri, is_lower ? t.lower : t.upper, a, b);
    }

    const SliceTriangulation& lo_;
    const SliceTriangulation& hi_;
    std::uint32_t nlo_;
    LocalSlice loc_lo_, loc_hi_;  ///< the builder works on these local vertex ids
    Adjacency adj_lo_, adj_hi_;
    std::vector<Point3> p_;            ///< slab vertex -> lifted coordinates
    std::vector<std::uint32_t> rank_;  ///< slab vertex -> perturbation rank
    double cross_err_ = detail::BoxFilter::kInfinity;   ///< box filter bound of cross_sign
    double sphere_err_ = detail::BoxFilter::kInfinity;  ///< and of the apex sphere
    SlabTetrahedra out_;
    std::vector<std::uint32_t> t12_head_;  ///< canonical lower halfedge -> a T12 over it
    std::vector<std::uint32_t> t12_next_;  ///< tetrahedron -> next T12 over its lower edge
    std::vector<std::uint32_t> t12_head_hi_;  ///< canonical upper halfedge -> a T12 over it
    std::vector<std::uint32_t> t12_next_hi_;  ///< tetrahedron -> next T12 over its upper edge
};

}  // namespace

Point3 lifted(const SliceTriangulation& lower, const SliceTriangulation& upper,
              std::uint32_t v) {
    const std::uint32_t n = static_cast<std::uint32_t>(lower.points.size());
    if (v < n) return {lower.points[v].x, lower.points[v].y, 0.0};
    const Point2 p = upper.points[v - n];
    return {p.x, p.y, 1.0};
}

SlabTetrahedra build_slab_tetrahedra(const SliceTriangulation& lower,
                                     const SliceTriangulation& upper) {
    assert(!lower.triangles.empty() && !upper.triangles.empty());
    SlabBuilder b(lower, upper);
    return b.run();
}

}  // namespace cmbg
