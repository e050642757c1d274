// bg_tetra_reference.cpp — the first slab builder (session 1), kept as the
// oracle of the optimised one in bg_tetra.cpp: gift-wrapping across faces
// over candidates taken from the two 2D triangulations, with orient3d /
// insphere_sos on lifted points for every decision and a hash map from
// (lower edge, upper edge) to the T12 tetrahedron, wrapping breadth first.
// The same tetrahedra as build_slab_tetrahedra (the perturbed Delaunay
// tetrahedra are unique), in another order; only the tests and bench_bg
// call it (it is not in libcmbg.a).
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
#include <algorithm>
#include <cassert>
#include <unordered_map>

#include "bg_tetra_reference.hpp"
#include "../../src/bg_internal.hpp"

namespace cmbg {
namespace {
namespace ref {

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

/// Vertex neighbours of a triangulation in compressed rows, each with the
/// halfedge that joins them (either direction).
struct Adjacency {
    std::vector<std::uint32_t> start;     ///< size n+1
    std::vector<std::uint32_t> neighbor;  ///< neighbour vertex
    std::vector<std::uint32_t> edge;      ///< a halfedge between the two

    explicit Adjacency(const SliceTriangulation& t) {
        const std::size_t n = t.points.size();
        start.assign(n + 1, 0);
        auto each = [&t](auto&& f) {
            for (std::uint32_t e = 0; e < t.triangles.size(); ++e) {
                const std::uint32_t a = t.triangles[e], b = t.triangles[next_he(e)];
                f(a, b, e);
                if (t.halfedges[e] == kNone) f(b, a, e);  // hull edge: the other direction too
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
std::uint32_t edge_in_triangle(const SliceTriangulation& t, std::uint32_t tri, std::uint32_t a,
                               std::uint32_t b) {
    for (std::uint32_t e = 3 * tri; e < 3 * tri + 3; ++e) {
        const std::uint32_t u = t.triangles[e], v = t.triangles[next_he(e)];
        if ((u == a && v == b) || (u == b && v == a)) return e;
    }
    assert(false && "edge not in triangle");
    return kNone;
}

class ReferenceBuilder {
public:
    ReferenceBuilder(const SliceTriangulation& lower, const SliceTriangulation& upper)
        : lo_(lower), hi_(upper), nlo_(static_cast<std::uint32_t>(lower.points.size())),
          adj_lo_(lower), adj_hi_(upper) {
        for (std::uint32_t r : lower.rank) rank_offset_ = std::max(rank_offset_, r + 1);
    }

    SlabTetrahedra run() {
        out_.t1_of_lower.assign(lo_.triangles.size() / 3, kNone);
        out_.t2_of_upper.assign(hi_.triangles.size() / 3, kNone);
        // A slab of n + m points has about 3.3 (n + m) tetrahedra, half of them T12.
        const std::size_t points = lo_.points.size() + hi_.points.size();
        out_.tets.reserve(points * kTetsPerPoint);
        t12_.reserve(points * kTetsPerPoint / 2);
        seed();
        for (std::uint32_t i = 0; i < out_.tets.size(); ++i)
            for (int f = 0; f < 4; ++f)
                if (out_.tets[i].nbr[f] == kNone) wrap(i, f);
        return std::move(out_);
    }

private:
    bool lower(std::uint32_t v) const { return v < nlo_; }
    Point3 pt(std::uint32_t v) const { return lifted(lo_, hi_, v); }
    std::uint32_t rank(std::uint32_t v) const {
        return lower(v) ? lo_.rank[v] : rank_offset_ + hi_.rank[v - nlo_];
    }
    Sign orient(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        return orient3d(pt(a), pt(b), pt(c), pt(d), &out_.counters);
    }
    /// Is e inside the sphere through a, b, c, d (positively oriented)?
    bool inside(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                std::uint32_t e) {
        return insphere_sos(pt(a), pt(b), pt(c), pt(d), pt(e), rank(a), rank(b), rank(c),
                            rank(d), rank(e), &out_.counters) == Sign::Positive;
    }

    /// The first tetrahedron: lower triangle 0 and the upper point nearest
    /// its circumcenter, found by a greedy walk over DT(upper).
    void seed() {
        const std::uint32_t a = lo_.triangles[0], b = lo_.triangles[1], c = lo_.triangles[2];
        // (b, a, c) is positively oriented with any point above the lower plane.
        std::uint32_t q = nlo_;
        for (bool moved = true; moved;) {
            moved = false;
            const std::uint32_t ql = q - nlo_;
            for (std::uint32_t k = adj_hi_.start[ql]; k < adj_hi_.start[ql + 1]; ++k) {
                const std::uint32_t cand = nlo_ + adj_hi_.neighbor[k];
                if (inside(b, a, c, q, cand)) {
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
        out_.tets.push_back(t);
    }

    struct Candidate {
        std::uint32_t vertex;
        std::uint32_t ref;  ///< triangle (same-plane apex) or halfedge (other plane)
    };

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
        const Adjacency& other_adj = two_lower ? adj_hi_ : adj_lo_;
        const std::uint32_t same_off = two_lower ? 0 : nlo_, other_off = two_lower ? nlo_ : 0;
        const std::uint32_t he = plane_edge(t, pair[0] - same_off, pair[1] - same_off, two_lower);

        // Candidates: apexes of the triangles at the edge, neighbours of single.
        Candidate cands[2];
        int nc = 0;
        for (std::uint32_t e : {he, same.halfedges[he]}) {
            if (e == kNone) continue;
            cands[nc++] = {same_off + same.triangles[prev_he(e)], e / 3};
        }
        const Sign side_x = orient(face[0], face[1], face[2], t.v[f]);
        assert(side_x != Sign::Zero);
        // Orient the face so that the far side is positive.
        std::uint32_t g0 = face[0], g1 = face[1];
        if (side_x == Sign::Positive) std::swap(g0, g1);
        const std::uint32_t g2 = face[2];
        std::uint32_t best = kNone, best_ref = kNone;
        bool best_same = false;
        auto consider = [&](std::uint32_t v, std::uint32_t ref, bool same_plane) {
            if (v == t.v[f]) return;
            if (orient(g0, g1, g2, v) != Sign::Positive) return;
            if (best == kNone || inside(g0, g1, g2, best, v)) {
                best = v;
                best_ref = ref;
                best_same = same_plane;
            }
        };
        for (int k = 0; k < nc; ++k) consider(cands[k].vertex, cands[k].ref, true);
        const std::uint32_t sl = single - other_off;
        for (std::uint32_t k = other_adj.start[sl]; k < other_adj.start[sl + 1]; ++k)
            consider(other_off + other_adj.neighbor[k], other_adj.edge[k], false);
        if (best == kNone) return;  // a convex-hull face

        SlabTet n;
        n.v = {g0, g1, g2, best};
        n.nbr = {kNone, kNone, kNone, kNone};
        std::uint32_t* slot = nullptr;
        std::uint64_t key = 0;
        if (best_same) {
            n.kind = two_lower ? TetKind::T1 : TetKind::T2;
            (two_lower ? n.lower : n.upper) = best_ref;
            slot = two_lower ? &out_.t1_of_lower[best_ref] : &out_.t2_of_upper[best_ref];
        } else {
            n.kind = TetKind::T12;
            const std::uint32_t same_edge = canonical(same, he);
            const std::uint32_t other_edge = canonical(two_lower ? hi_ : lo_, best_ref);
            n.lower = two_lower ? same_edge : other_edge;
            n.upper = two_lower ? other_edge : same_edge;
            key = (static_cast<std::uint64_t>(n.lower) << 32) | n.upper;
            auto it = t12_.find(key);
            slot = it == t12_.end() ? nullptr : &it->second;
        }
        std::uint32_t j = slot ? *slot : kNone;
        if (j == kNone) {
            j = static_cast<std::uint32_t>(out_.tets.size());
            n.nbr[3] = i;
            out_.tets.push_back(n);
            if (best_same)
                *slot = j;
            else
                t12_.emplace(key, j);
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
        const SliceTriangulation& s = is_lower ? lo_ : hi_;
        if (t.kind == TetKind::T12) return is_lower ? t.lower : t.upper;
        return edge_in_triangle(s, is_lower ? t.lower : t.upper, a, b);
    }

    const SliceTriangulation& lo_;
    const SliceTriangulation& hi_;
    std::uint32_t nlo_;
    Adjacency adj_lo_, adj_hi_;
    std::uint32_t rank_offset_ = 0;
    SlabTetrahedra out_;
    // Looked up by key only, never iterated: the output order does not
    // depend on the hash function.
    std::unordered_map<std::uint64_t, std::uint32_t> t12_;
};

}  // namespace ref
}  // namespace

namespace detail {

SlabTetrahedra build_slab_tetrahedra_reference(const SliceTriangulation& lower,
                                               const SliceTriangulation& upper) {
    assert(!lower.triangles.empty() && !upper.triangles.empty());
    ref::ReferenceBuilder b(lower, upper);
    return b.run();
}

}  // namespace detail
}  // namespace cmbg
