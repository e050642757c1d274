// The elimination (bg_eliminate.cpp) against its first version, kept here
// as the oracle: rules 1-5 redone on the whole slab in every pass. Both
// must keep the same tetrahedra and count the same removals per rule, on
// random slabs with region labels from random disks (solid-like regions,
// so rules 3-5 find work) and from coin flips per triangle (chaotic
// regions), on grids and on identical slices.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../src/bg_internal.hpp"
#include "cmbg/delaunay.hpp"
#include "test_bg_util.hpp"
#include "test_rng.hpp"

using namespace cmbg;

namespace {
namespace oracle {

/// Is either triangle next to halfedge e inside the region?
bool edge_touches_inside(const SliceTriangulation& t, std::uint32_t e) {
    if (t.inside[e / 3]) return true;
    const std::uint32_t tw = t.halfedges[e];
    return tw != kNone && t.inside[tw / 3];
}

/// Does either triangle next to halfedge e carry a kept tetrahedron?
bool edge_touches_kept(const SliceTriangulation& t, std::uint32_t e,
                       const std::vector<std::uint32_t>& tet_of_triangle,
                       const std::vector<std::uint8_t>& kept) {
    auto carried = [&](std::uint32_t tri) { return kept[tet_of_triangle[tri]] != 0; };
    if (carried(e / 3)) return true;
    const std::uint32_t tw = t.halfedges[e];
    return tw != kNone && carried(tw / 3);
}

/// Rule 3: removes kept components without a T12; returns how many tetrahedra.
std::uint32_t remove_components_without_t12(const SlabTetrahedra& slab,
                                             std::vector<std::uint8_t>& kept) {
    const std::uint32_t n = static_cast<std::uint32_t>(slab.tets.size());
    std::vector<std::uint32_t> comp(n, kNone), stack, members;
    std::uint32_t removed = 0;
    for (std::uint32_t s = 0; s < n; ++s) {
        if (!kept[s] || comp[s] != kNone) continue;
        bool has_t12 = false;
        members.clear();
        stack.push_back(s);
        comp[s] = s;
        while (!stack.empty()) {
            const std::uint32_t i = stack.back();
            stack.pop_back();
            members.push_back(i);
            has_t12 |= slab.tets[i].kind == TetKind::T12;
            for (std::uint32_t j : slab.tets[i].nbr)
                if (j != kNone && kept[j] && comp[j] == kNone) {
                    comp[j] = s;
                    stack.push_back(j);
                }
        }
        if (!has_t12) {
            for (std::uint32_t i : members) kept[i] = 0;
            removed += static_cast<std::uint32_t>(members.size());
        }
    }
    return removed;
}

/// The tetrahedra around slice edge e (halfedge of the lower slice when
/// is_lower), in order, starting from the tetrahedron over e's own triangle
/// and ending at the one over the twin triangle or at the convex hull.
void edge_fan(const SliceTriangulation& t, bool is_lower, std::uint32_t e,
              const SlabTetrahedra& slab, std::uint32_t nlo, std::vector<std::uint32_t>& fan) {
    fan.clear();
    const std::uint32_t off = is_lower ? 0 : nlo;
    const std::uint32_t a = off + t.triangles[e];
    const std::uint32_t b = off + t.triangles[e % 3 == 2 ? e - 2 : e + 1];
    std::uint32_t i = (is_lower ? slab.t1_of_lower : slab.t2_of_upper)[e / 3];
    std::uint32_t w = off + t.triangles[e % 3 == 0 ? e + 2 : e - 1];  // entered through the plane
    for (std::size_t guard = 0; guard <= slab.tets.size(); ++guard) {
        fan.push_back(i);
        const SlabTet& tet = slab.tets[i];
        int leave = -1;
        std::uint32_t y = kNone;
        for (int k = 0; k < 4; ++k)
            if (tet.v[k] == w) leave = k;
            else if (tet.v[k] != a && tet.v[k] != b) y = tet.v[k];
        const std::uint32_t j = tet.nbr[leave];
        if (j == kNone) return;  // the convex hull, or the plane on the far side
        w = y;
        i = j;
    }
}

/// Rule 4 on one slice: returns how many kept tetrahedra it removed.
std::uint32_t enforce_manifold_fans(const SliceTriangulation& t, bool is_lower,
                                    const SlabTetrahedra& slab, std::uint32_t nlo,
                                    std::vector<std::uint8_t>& kept) {
    std::uint32_t removed = 0;
    std::vector<std::uint32_t> fan;
    for (std::uint32_t e = 0; e < t.triangles.size(); ++e) {
        const std::uint32_t tw = t.halfedges[e];
        if (!t.inside[e / 3]) continue;
        const bool contour = tw == kNone || !t.inside[tw / 3];
        if (!contour && tw < e) continue;  // an inside edge: once, from its smaller halfedge
        edge_fan(t, is_lower, e, slab, nlo, fan);
        std::size_t first_gap = fan.size(), last_gap = fan.size();
        for (std::size_t k = 0; k < fan.size(); ++k)
            if (!kept[fan[k]]) {
                if (first_gap == fan.size()) first_gap = k;
                last_gap = k;
            }
        if (first_gap == fan.size()) continue;
        const std::size_t end = contour ? fan.size() : last_gap;
        for (std::size_t k = first_gap; k < end; ++k)
            if (kept[fan[k]] && slab.tets[fan[k]].kind == TetKind::T12) {
                kept[fan[k]] = 0;
                ++removed;
            }
    }
    return removed;
}

/// The tetrahedra around the edge (p, q) joining a lower and an upper vertex,
/// in cyclic order starting at tetrahedron start (which contains both).
/// closed is false when the fan is open at the convex hull; the fan then
/// runs from one hull face to the other.
void cross_edge_fan(const SlabTetrahedra& slab, std::uint32_t start, std::uint32_t p,
                    std::uint32_t q, std::vector<std::uint32_t>& fan, bool& closed) {
    // Walks from tet through the face opposite `away` until the hull or back at start.
    auto walk = [&](std::uint32_t tet, std::uint32_t away, std::vector<std::uint32_t>& out) {
        for (std::size_t guard = 0; guard <= slab.tets.size(); ++guard) {
            const SlabTet& t = slab.tets[tet];
            int leave = -1;
            std::uint32_t keep = kNone;
            for (int k = 0; k < 4; ++k)
                if (t.v[k] == away) leave = k;
                else if (t.v[k] != p && t.v[k] != q) keep = t.v[k];
            const std::uint32_t next = t.nbr[leave];
            if (next == kNone) return false;
            if (next == start) return true;
            out.push_back(next);
            away = keep;
            tet = next;
        }
        return false;
    };
    fan.assign(1, start);
    const SlabTet& s = slab.tets[start];
    std::uint32_t others[2];
    int no = 0;
    for (std::uint32_t v : s.v)
        if (v != p && v != q) others[no++] = v;
    closed = walk(start, others[0], fan);
    if (closed) return;
    std::vector<std::uint32_t> back;
    walk(start, others[1], back);
    std::reverse(back.begin(), back.end());
    back.insert(back.end(), fan.begin(), fan.end());
    fan.swap(back);
}

/// Rule 5: returns how many kept tetrahedra it removed.
std::uint32_t enforce_manifold_cross_edges(const SlabTetrahedra& slab, std::uint32_t nlo,
                                           std::vector<std::uint8_t>& kept) {
    // Surface faces of the current solid, keyed by their cross edges.
    struct Use {
        std::uint64_t edge;
        std::uint32_t tet;
    };
    std::vector<Use> uses;
    for (std::uint32_t i = 0; i < slab.tets.size(); ++i) {
        if (!kept[i]) continue;
        const SlabTet& t = slab.tets[i];
        for (int f = 0; f < 4; ++f) {
            if (t.nbr[f] != kNone && kept[t.nbr[f]]) continue;
            const std::array<std::uint32_t, 3> tri = detail::outward_face(t, f);
            if (detail::planar_face(tri, nlo)) continue;
            for (int k = 0; k < 3; ++k) {
                std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
                if ((a < nlo) == (b < nlo)) continue;  // a slice edge: rule 4's business
                if (a > b) std::swap(a, b);
                uses.push_back({(static_cast<std::uint64_t>(a) << 32) | b, i});
            }
        }
    }
    std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) {
        return x.edge < y.edge || (x.edge == y.edge && x.tet < y.tet);
    });
    std::uint32_t removed = 0;
    std::vector<std::uint32_t> fan;
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].edge == uses[i].edge) ++j;
        const std::size_t count = j - i;
        const std::uint32_t start = uses[i].tet;
        const std::uint64_t edge = uses[i].edge;
        i = j;
        if (count <= 2 || !kept[start]) continue;
        bool closed = false;
        cross_edge_fan(slab, start, static_cast<std::uint32_t>(edge >> 32),
                       static_cast<std::uint32_t>(edge & 0xffffffffu), fan, closed);
        // Runs of kept tetrahedra; a closed fan starts at a kept one, so a
        // run that wraps around is the first and the last joined.
        std::vector<std::pair<std::size_t, std::size_t>> runs;  // [begin, end)
        for (std::size_t k = 0; k < fan.size();) {
            if (!kept[fan[k]]) {
                ++k;
                continue;
            }
            std::size_t e = k;
            while (e < fan.size() && kept[fan[e]]) ++e;
            runs.push_back({k, e});
            k = e;
        }
        if (closed && runs.size() > 1 && runs.back().second == fan.size()) {
            runs.front().first = runs.back().first;  // wraps: mark by a begin > end
            runs.pop_back();
        }
        if (runs.size() <= 1) continue;
        auto run_tets = [&](const std::pair<std::size_t, std::size_t>& r) {
            std::vector<std::uint32_t> out;
            // (Fixed as in bg_eliminate.cpp: an open fan's last run ends at
            // fan.size(), where the first version looped forever.)
            const std::size_t count = r.first < r.second ? r.second - r.first
                                                         : fan.size() - r.first + r.second;
            for (std::size_t k = 0; k < count; ++k) out.push_back(fan[(r.first + k) % fan.size()]);
            return out;
        };
        std::size_t keeper = 0, best_size = 0;
        bool best_covers = false;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const std::vector<std::uint32_t> tets = run_tets(runs[r]);
            bool covers = false;
            for (std::uint32_t t : tets) covers |= slab.tets[t].kind != TetKind::T12;
            if ((covers && !best_covers) || (covers == best_covers && tets.size() > best_size)) {
                keeper = r;
                best_size = tets.size();
                best_covers = covers;
            }
        }
        for (std::size_t r = 0; r < runs.size(); ++r) {
            if (r == keeper) continue;
            for (std::uint32_t t : run_tets(runs[r]))
                if (kept[t]) {  // a T1/T2 removed here leaves its triangle to a cap
                    kept[t] = 0;
                    ++removed;
                }
        }
    }
    return removed;
}

void eliminate_reference(const SliceTriangulation& lower, const SliceTriangulation& upper,
               const SlabTetrahedra& slab, SlabSurface& out) {
    const std::uint32_t n = static_cast<std::uint32_t>(slab.tets.size());
    std::vector<std::uint8_t>& kept = out.kept;
    kept.assign(n, 1);
    // Rule 1.
    for (std::uint32_t i = 0; i < n; ++i) {
        const SlabTet& t = slab.tets[i];
        bool outside = false;
        if (t.kind == TetKind::T1) outside = !lower.inside[t.lower];
        if (t.kind == TetKind::T2) outside = !upper.inside[t.upper];
        if (t.kind == TetKind::T12)
            outside = !edge_touches_inside(lower, t.lower) || !edge_touches_inside(upper, t.upper);
        if (outside) {
            kept[i] = 0;
            ++out.removed_outside;
        }
    }
    // Rules 2, 3 and 4 to a fixed point.
    const std::uint32_t nlo = static_cast<std::uint32_t>(lower.points.size());
    for (bool changed = true; changed;) {
        changed = false;
        for (std::uint32_t i = 0; i < n; ++i) {
            const SlabTet& t = slab.tets[i];
            if (!kept[i] || t.kind != TetKind::T12) continue;
            if (!edge_touches_kept(lower, t.lower, slab.t1_of_lower, kept) ||
                !edge_touches_kept(upper, t.upper, slab.t2_of_upper, kept)) {
                kept[i] = 0;
                ++out.removed_non_solid;
                changed = true;
            }
        }
        const std::uint32_t r = remove_components_without_t12(slab, kept);
        out.removed_no_t12 += r;
        const std::uint32_t m = enforce_manifold_fans(lower, true, slab, nlo, kept) +
                                enforce_manifold_fans(upper, false, slab, nlo, kept);
        const std::uint32_t c = m == 0 ? enforce_manifold_cross_edges(slab, nlo, kept) : 0;
        out.removed_pinch += m + c;
        changed |= r > 0 || m > 0 || c > 0;
    }
}

}  // namespace oracle

SliceTriangulation as_slice(const std::vector<Point2>& p) { return bgtest::as_slice(p, 0); }

/// Labels triangles inside when their centroid lies in an odd number of
/// the disks (centre, radius).
void label_by_disks(SliceTriangulation& t, const std::vector<std::array<double, 3>>& disks) {
    for (std::size_t k = 0; k < t.inside.size(); ++k) {
        double gx = 0, gy = 0;
        for (int c = 0; c < 3; ++c) {
            gx += t.points[t.triangles[3 * k + c]].x / 3;
            gy += t.points[t.triangles[3 * k + c]].y / 3;
        }
        int parity = 0;
        for (const auto& d : disks) parity ^= (gx - d[0]) * (gx - d[0]) + (gy - d[1]) * (gy - d[1]) < d[2] * d[2];
        t.inside[k] = static_cast<std::uint8_t>(parity);
    }
}

std::vector<std::array<double, 3>> random_disks(testrng::SplitMix64& rng, int n) {
    std::vector<std::array<double, 3>> d;
    for (int i = 0; i < n; ++i) d.push_back({rng.uniform(), rng.uniform(), rng.uniform(0.05, 0.4)});
    return d;
}

/// Both eliminations on one slab; returns how many tetrahedra the new one removed.
std::size_t expect_same(const SliceTriangulation& lo, const SliceTriangulation& hi) {
    const SlabTetrahedra slab = build_slab_tetrahedra(lo, hi);
    SlabSurface fast, ref;
    detail::eliminate(lo, hi, slab, fast);
    oracle::eliminate_reference(lo, hi, slab, ref);
    CHECK(fast.kept == ref.kept);
    CHECK(fast.removed_outside == ref.removed_outside);
    CHECK(fast.removed_non_solid == ref.removed_non_solid);
    CHECK(fast.removed_no_t12 == ref.removed_no_t12);
    CHECK(fast.removed_pinch == ref.removed_pinch);
    return static_cast<std::size_t>(std::count(fast.kept.begin(), fast.kept.end(), 0));
}

}  // namespace

TEST_SUITE("bg") {

TEST_CASE("elimination = its first version: random slabs, disk regions and coin flips") {
    testrng::SplitMix64 rng(77);
    std::uint64_t rule3 = 0, rule4or5 = 0;
    for (int c = 0; c < 60; ++c) {
        const int n = 50 + rng.below(600);
        std::vector<Point2> a(n), b(n + rng.below(100));
        for (Point2& p : a) p = {rng.uniform(), rng.uniform()};
        for (Point2& p : b) p = {rng.uniform(), rng.uniform()};
        SliceTriangulation lo = as_slice(a), hi = as_slice(b);
        if (c % 3 == 2) {
            for (auto& v : lo.inside) v = static_cast<std::uint8_t>(rng.below(4) != 0);
            for (auto& v : hi.inside) v = static_cast<std::uint8_t>(rng.below(4) != 0);
        } else {
            label_by_disks(lo, random_disks(rng, 1 + rng.below(5)));
            label_by_disks(hi, random_disks(rng, 1 + rng.below(5)));
        }
        expect_same(lo, hi);
        const SlabTetrahedra slab = build_slab_tetrahedra(lo, hi);
        SlabSurface s;
        detail::eliminate(lo, hi, slab, s);
        rule3 += s.removed_no_t12;
        rule4or5 += s.removed_pinch;
    }
    // The cases exercise the later rules, not only rule 1.
    CHECK(rule3 > 0);
    CHECK(rule4or5 > 0);
}

TEST_CASE("elimination = its first version: grids and identical slices") {
    testrng::SplitMix64 rng(78);
    for (int c = 0; c < 20; ++c) {
        const int g = 4 + rng.below(12);
        std::vector<Point2> a, b;
        for (int i = 0; i < g; ++i)
            for (int j = 0; j < g; ++j) a.push_back({i / double(g), j / double(g)});
        b = a;
        if (c % 2) std::reverse(b.begin(), b.end());  // other ranks
        SliceTriangulation lo = as_slice(a), hi = as_slice(b);
        label_by_disks(lo, random_disks(rng, 1 + rng.below(4)));
        label_by_disks(hi, c % 4 == 0 ? std::vector<std::array<double, 3>>{{0.5, 0.5, 0.3}}
                                      : random_disks(rng, 1 + rng.below(4)));
        expect_same(lo, hi);
    }
}

}  // TEST_SUITE
