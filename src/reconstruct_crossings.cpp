// reconstruct_crossings.cpp — the crossing test between the surfacing calls
// of one slab (reconstruct_crossings.hpp), for run_slab's fallback.
//
// Three box filters, then the exact pair test of the B-Rep module
// (triangles_intersect: orient3d / orient2d only, corners shared when their
// coordinates are equal). Boxes are closed, so touching boxes are
// candidates and a filter never drops an intersecting pair:
//   1. calls against calls (2D sweep, candidate_pairs, then z ranges);
//   2. triangles of calls that have a partner against the partners' boxes
//      (box by box for a few partners, else a sweep);
//   3. per pair of calls (a, b): a's triangles inside b's box against b's
//      triangles inside a's box.
// The sweeps order nothing by address or hash: the result depends only on
// the mesh and call_of.
#include "reconstruct_crossings.hpp"

#include <algorithm>
#include <array>

#include "cmbg/mapping.hpp"

namespace cmbg::detail {
namespace {

using Pair = std::pair<std::uint32_t, std::uint32_t>;

/// Up to this many partner calls, a call's triangles are tested against
/// the partners' boxes one by one (cheaper than a sweep); beyond, by a
/// sweep, so that the cost stays O((n + k) log n) for any number of calls.
constexpr std::size_t kLinearPartners = 8;

/// A closed 3D box as its xy box plus a z range.
struct Box3z {
    Box2 xy;
    double zlo = 0.0, zhi = 0.0;
};

/// The box of triangle t.
Box3z triangle_box(const TriangleMesh& mesh, std::uint32_t t) {
    Box3z b;
    b.zlo = mesh.vertices[mesh.triangles[t][0]].z;
    b.zhi = b.zlo;
    for (std::uint32_t v : mesh.triangles[t]) {
        const Point3& p = mesh.vertices[v];
        b.xy.add(Point2{p.x, p.y});
        b.zlo = std::min(b.zlo, p.z);
        b.zhi = std::max(b.zhi, p.z);
    }
    return b;
}

/// Whether the z ranges of two boxes meet (closed).
bool z_meet(const Box3z& a, const Box3z& b) { return !(a.zhi < b.zlo || b.zhi < a.zlo); }

/// Whether a triangle with this box lies in one z plane.
bool flat(const Box3z& b) { return b.zlo == b.zhi; }

/// Whether the part of t or of u in the plane z = plane_z is an edge whose
/// two corners are corners of the other's part in the plane.
bool edge_in_other(const TriangleMesh& mesh, std::uint32_t t, std::uint32_t u, double plane_z) {
    std::uint32_t in[2][3], count[2] = {0, 0};
    const std::uint32_t tri[2] = {t, u};
    for (int s = 0; s < 2; ++s)
        for (std::uint32_t v : mesh.triangles[tri[s]])
            if (mesh.vertices[v].z == plane_z) in[s][count[s]++] = v;
    for (int s = 0; s < 2; ++s) {
        if (count[s] != 2) continue;
        int found = 0;
        for (std::uint32_t k = 0; k < count[1 - s]; ++k)
            found += (in[1 - s][k] == in[s][0]) + (in[1 - s][k] == in[s][1]);
        if (found == 2) return true;
    }
    return false;
}

/// Whether triangle u is triangle t with the opposite orientation (same
/// vertex ids): a pair the assembly cancels.
bool opposite_twins(const TriangleMesh& mesh, std::uint32_t t, std::uint32_t u) {
    const std::array<std::uint32_t, 3>& a = mesh.triangles[t];
    const std::array<std::uint32_t, 3>& b = mesh.triangles[u];
    for (int r = 0; r < 3; ++r)  // b reversed, rotated by r, equals a?
        if (a[0] == b[r] && a[1] == b[(r + 2) % 3] && a[2] == b[(r + 1) % 3]) return true;
    return false;
}

/// A triangle t of call `own` that lies in the box of call `other`.
struct Hit {
    std::uint32_t a, b;  ///< the call pair, a < b
    std::uint32_t side;  ///< 0: t belongs to a, 1: to b
    std::uint32_t t;
    bool operator<(const Hit& o) const {
        if (a != o.a) return a < o.a;
        if (b != o.b) return b < o.b;
        if (side != o.side) return side < o.side;
        return t < o.t;
    }
};

}  // namespace

CallCrossings find_call_crossings(const TriangleMesh& mesh, const std::vector<std::uint32_t>& call_of,
                                  std::uint32_t call_count, const CrossingFilter& filter) {
    CallCrossings out;
    const std::uint32_t n = static_cast<std::uint32_t>(mesh.triangles.size());
    std::vector<Box3z> tri_box(n);
    std::vector<Box3z> call_box(call_count);
    std::vector<bool> call_seen(call_count, false);
    for (std::uint32_t t = 0; t < n; ++t) {
        tri_box[t] = triangle_box(mesh, t);
        if (filter.xy) tri_box[t].xy = (*filter.xy)[t];
        Box3z& c = call_box[call_of[t]];
        if (!call_seen[call_of[t]]) {
            c = tri_box[t];
            call_seen[call_of[t]] = true;
            continue;
        }
        c.xy.add(tri_box[t].xy);
        c.zlo = std::min(c.zlo, tri_box[t].zlo);
        c.zhi = std::max(c.zhi, tri_box[t].zhi);
    }
    // 1. calls whose boxes overlap: the partners of each call.
    std::vector<Box2> xy(call_count);
    for (std::uint32_t c = 0; c < call_count; ++c) xy[c] = call_box[c].xy;
    std::vector<std::vector<std::uint32_t>> partners(call_count);
    bool any = false;
    for (const Pair& p : candidate_pairs(xy, xy)) {
        if (p.first >= p.second || !z_meet(call_box[p.first], call_box[p.second])) continue;
        if (filter.side && (*filter.side)[p.first] == (*filter.side)[p.second]) continue;
        partners[p.first].push_back(p.second);
        partners[p.second].push_back(p.first);
        any = true;
    }
    if (!any) return out;
    // 2. triangles of calls with partners against the partners' boxes: one
    // box test per partner for calls with few partners (the usual case: a
    // hole call inside its solid's call), a sweep for the others.
    std::vector<Hit> hits;
    auto hit = [&](std::uint32_t t, std::uint32_t other) {
        const std::uint32_t own = call_of[t];
        if (!z_meet(tri_box[t], call_box[other])) return;
        hits.push_back(own < other ? Hit{own, other, 0, t} : Hit{other, own, 1, t});
    };
    std::vector<Box2> tri_xy(n);  // empty (skipped by the sweep) unless swept
    bool sweep = false;
    for (std::uint32_t t = 0; t < n; ++t) {
        const std::vector<std::uint32_t>& p = partners[call_of[t]];
        if (p.size() > kLinearPartners) {
            tri_xy[t] = tri_box[t].xy;
            sweep = true;
            continue;
        }
        for (std::uint32_t other : p)
            if (tri_box[t].xy.overlaps(call_box[other].xy)) hit(t, other);
    }
    if (sweep) {
        for (std::uint32_t c = 0; c < call_count; ++c)
            if (partners[c].empty()) xy[c] = Box2{};
        for (const Pair& p : candidate_pairs(tri_xy, xy))
            if (p.second != call_of[p.first] &&
                (!filter.side || (*filter.side)[p.second] != (*filter.side)[call_of[p.first]]))
                hit(p.first, p.second);
    }
    std::sort(hits.begin(), hits.end());
    // 3. per pair of calls, triangles against triangles, then the exact test.
    std::vector<std::int8_t> degenerate(n, -1);  // -1 not yet known
    auto usable = [&](std::uint32_t t) {
        if (degenerate[t] < 0) degenerate[t] = is_degenerate(mesh, t) ? 1 : 0;
        return degenerate[t] == 0;
    };
    std::vector<std::uint32_t> list[2];
    std::vector<Box2> boxes[2];
    for (std::size_t i = 0; i < hits.size();) {
        std::size_t j = i;
        list[0].clear();
        list[1].clear();
        for (; j < hits.size() && hits[j].a == hits[i].a && hits[j].b == hits[i].b; ++j)
            list[hits[j].side].push_back(hits[j].t);
        const Pair calls{hits[i].a, hits[i].b};
        i = j;
        if (list[0].empty() || list[1].empty()) continue;
        for (int s = 0; s < 2; ++s) {
            boxes[s].clear();
            for (std::uint32_t t : list[s]) boxes[s].push_back(tri_box[t].xy);
        }
        bool crossed = false;
        for (const Pair& q : candidate_pairs(boxes[0], boxes[1])) {
            const std::uint32_t t = list[0][q.first], u = list[1][q.second];
            if (!z_meet(tri_box[t], tri_box[u]) || opposite_twins(mesh, t, u)) continue;
            if (filter.skip_flat_pairs && flat(tri_box[t]) && flat(tri_box[u])) continue;
            if (filter.in_plane && edge_in_other(mesh, t, u, filter.plane_z)) continue;
            if (!usable(t) || !usable(u)) continue;
            ++out.tested_pairs;
            if (!triangles_intersect(mesh, t, u)) continue;
            ++out.crossing_pairs;
            crossed = true;
        }
        if (crossed) out.calls.push_back(calls);
    }
    return out;
}

}  // namespace cmbg::detail
