// bg_eliminate.cpp — elimination of non-solid tetrahedra of a slab
// (bg.hpp, ARCHITECTURE.md decision 4):
//   rule 1  remove a T1 (T2) over a lower (upper) triangle outside the
//           region, and a T12 whose lower or upper edge has no inside
//           triangle on either side;
//   rule 2  keep a T12 only if, on each slice, a triangle next to its edge
//           carries a kept T1 (T2);
//   rule 3  remove facet-connected components of kept tetrahedra that
//           contain no T12;
//   rule 4  (manifold fans) around every slice edge that bounds the region
//           the kept tetrahedra must form one run starting at the inside
//           triangle's T1/T2 — a later kept run would put a third face on
//           the contour edge, the pinch the public BG codes repair; around an
//           edge inside the region the removed tetrahedra must form one run.
//           Later kept T12 are removed.
//   rule 5  (manifold fans) around every edge joining a lower and an upper
//           vertex that the surface uses more than twice, the kept
//           tetrahedra form several runs; all but one run are removed (the
//           run holding a T1/T2 is kept, else the largest; a T1/T2 removed
//           this way leaves its slice triangle to a cap).
//   Rules 2–5 repeat until nothing changes.
//
// Cost. Each pass used to redo every rule on the whole slab (1.7 passes per
// call on the synthetic stacks; rule 4's fan walks were 3.7% of a whole
// reconstruction). Now, with the same removals in the same order:
//   - rule 4 re-examines a slice edge only when a tetrahedron of its fan was
//     removed since it was last examined (an examination changes nothing
//     when repeated: the first and last gap of the fan stay where they are),
//     so after the first pass only edges next to removals are walked; and
//     a count of the removed tetrahedra in each fan spares the walk where
//     the rule cannot remove anything (an inside edge with fewer than two
//     gaps, a contour edge whose one gap is the last tetrahedron);
//   - rule 3's search stops at the first T12 of a component, or when it
//     meets a tetrahedron an earlier search of the same pass reached (that
//     component has a T12, or it would have been removed);
//   - all scratch arrays live in one Eliminator per call.
#include <algorithm>

#include "bg_internal.hpp"

namespace cmbg {
namespace {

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
    fan.clear();  // clear + push_back: assign(1, x) is an out-of-line call (541k per syn0)
    fan.push_back(start);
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

/// Is either triangle next to halfedge e inside the region?
bool edge_touches_inside(const SliceTriangulation& t, std::uint32_t e) {
    if (t.inside[e / 3]) return true;
    const std::uint32_t tw = t.halfedges[e];
    return tw != kNone && t.inside[tw / 3];
}

/// The elimination of one slab, with its scratch arrays.
class Eliminator {
public:
    Eliminator(const SliceTriangulation& lower, const SliceTriangulation& upper,
               const SlabTetrahedra& slab, SlabSurface& out)
        : lo_(lower), hi_(upper), slab_(slab), out_(out), kept_(out.kept),
          n_(static_cast<std::uint32_t>(slab.tets.size())),
          nlo_(static_cast<std::uint32_t>(lower.points.size())) {}

    void run() {
        kept_.assign(n_, 1);
        rule1();
        // Every slice edge is examined in the first pass of rule 4.
        dirty_lo_.assign(lo_.triangles.size(), 1);
        dirty_hi_.assign(hi_.triangles.size(), 1);
        gaps_lo_.assign(lo_.triangles.size(), 0);
        gaps_hi_.assign(hi_.triangles.size(), 0);
        for (std::uint32_t i = 0; i < n_; ++i)
            if (!kept_[i]) touch(i);
        comp_.resize(n_);
        // Rules 2, 3 and 4 to a fixed point (5 when 4 removed nothing).
        for (bool changed = true; changed;) {
            changed = rule2() > 0;
            const std::uint32_t r = rule3();
            out_.removed_no_t12 += r;
            const std::uint32_t m = rule4(lo_, true) + rule4(hi_, false);
            const std::uint32_t c = m == 0 ? rule5() : 0;
            out_.removed_pinch += m + c;
            changed |= r > 0 || m > 0 || c > 0;
        }
    }

private:
    /// Notes a removed tetrahedron of the fan of the undirected slice edge
    /// of halfedge e: one more gap there, and the edge is due for rule 4.
    static void mark(const SliceTriangulation& t, std::vector<std::uint8_t>& dirty,
                     std::vector<std::uint32_t>& gaps, std::uint32_t e) {
        dirty[e] = 1;
        ++gaps[e];
        const std::uint32_t tw = t.halfedges[e];
        if (tw != kNone) {
            dirty[tw] = 1;
            ++gaps[tw];
        }
    }

    /// Records removed tetrahedron i at the slice edges whose fans hold it
    /// (a T1's or T2's three, a T12's lower and upper edge).
    void touch(std::uint32_t i) {
        const SlabTet& t = slab_.tets[i];
        if (t.kind == TetKind::T1) {
            for (std::uint32_t k = 0; k < 3; ++k) mark(lo_, dirty_lo_, gaps_lo_, 3 * t.lower + k);
        } else if (t.kind == TetKind::T2) {
            for (std::uint32_t k = 0; k < 3; ++k) mark(hi_, dirty_hi_, gaps_hi_, 3 * t.upper + k);
        } else {
            mark(lo_, dirty_lo_, gaps_lo_, t.lower);
            mark(hi_, dirty_hi_, gaps_hi_, t.upper);
        }
    }

    /// Removes kept tetrahedron i.
    void remove(std::uint32_t i) {
        kept_[i] = 0;
        touch(i);
    }

    /// Rule 1 (before any rule 4 bookkeeping: every edge starts due).
    void rule1() {
        for (std::uint32_t i = 0; i < n_; ++i) {
            const SlabTet& t = slab_.tets[i];
            bool outside = false;
            if (t.kind == TetKind::T1) outside = !lo_.inside[t.lower];
            if (t.kind == TetKind::T2) outside = !hi_.inside[t.upper];
            if (t.kind == TetKind::T12)
                outside = !edge_touches_inside(lo_, t.lower) || !edge_touches_inside(hi_, t.upper);
            if (outside) {
                kept_[i] = 0;
                ++out_.removed_outside;
            }
        }
    }

    /// Does either triangle next to halfedge e carry a kept tetrahedron?
    bool edge_touches_kept(const SliceTriangulation& t, std::uint32_t e,
                           const std::vector<std::uint32_t>& tet_of_triangle) const {
        if (kept_[tet_of_triangle[e / 3]]) return true;
        const std::uint32_t tw = t.halfedges[e];
        return tw != kNone && kept_[tet_of_triangle[tw / 3]];
    }

    /// Rule 2: returns how many tetrahedra it removed.
    std::uint32_t rule2() {
        std::uint32_t removed = 0;
        for (std::uint32_t i = 0; i < n_; ++i) {
            const SlabTet& t = slab_.tets[i];
            if (!kept_[i] || t.kind != TetKind::T12) continue;
            if (!edge_touches_kept(lo_, t.lower, slab_.t1_of_lower) ||
                !edge_touches_kept(hi_, t.upper, slab_.t2_of_upper)) {
                remove(i);
                ++removed;
            }
        }
        out_.removed_non_solid += removed;
        return removed;
    }

    /// Rule 3: removes kept components without a T12; returns how many tetrahedra.
    std::uint32_t rule3() {
        std::fill(comp_.begin(), comp_.end(), kNone);
        std::uint32_t removed = 0;
        for (std::uint32_t s = 0; s < n_; ++s) {
            if (!kept_[s] || comp_[s] != kNone) continue;
            bool has_t12 = false;
            members_.clear();
            stack_.clear();
            stack_.push_back(s);
            comp_[s] = s;
            while (!stack_.empty() && !has_t12) {
                const std::uint32_t i = stack_.back();
                stack_.pop_back();
                members_.push_back(i);
                if (slab_.tets[i].kind == TetKind::T12) {
                    has_t12 = true;
                    break;
                }
                for (std::uint32_t j : slab_.tets[i].nbr) {
                    if (j == kNone || !kept_[j] || comp_[j] == s) continue;
                    if (comp_[j] != kNone) {  // reached by an earlier search: it had a T12
                        has_t12 = true;
                        break;
                    }
                    comp_[j] = s;
                    stack_.push_back(j);
                }
            }
            if (!has_t12) {
                for (std::uint32_t i : members_) remove(i);
                removed += static_cast<std::uint32_t>(members_.size());
            }
        }
        return removed;
    }

    /// The tetrahedra around slice edge e (halfedge of the lower slice when
    /// is_lower), in order, starting from the tetrahedron over e's own
    /// triangle and ending at the one over the twin triangle or at the
    /// convex hull.
    void edge_fan(const SliceTriangulation& t, bool is_lower, std::uint32_t e) {
        fan_.clear();
        const std::uint32_t off = is_lower ? 0 : nlo_;
        const std::uint32_t a = off + t.triangles[e];
        const std::uint32_t b = off + t.triangles[e % 3 == 2 ? e - 2 : e + 1];
        std::uint32_t i = (is_lower ? slab_.t1_of_lower : slab_.t2_of_upper)[e / 3];
        std::uint32_t w = off + t.triangles[e % 3 == 0 ? e + 2 : e - 1];  // entered through the plane
        for (std::size_t guard = 0; guard <= slab_.tets.size(); ++guard) {
            fan_.push_back(i);
            const SlabTet& tet = slab_.tets[i];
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
    std::uint32_t rule4(const SliceTriangulation& t, bool is_lower) {
        std::vector<std::uint8_t>& dirty = is_lower ? dirty_lo_ : dirty_hi_;
        std::uint32_t removed = 0;
        for (std::uint32_t e = 0; e < t.triangles.size(); ++e) {
            if (!dirty[e]) continue;  // its fan is as when it was last examined
            const std::uint32_t tw = t.halfedges[e];
            if (!t.inside[e / 3]) continue;
            const bool contour = tw == kNone || !t.inside[tw / 3];
            if (!contour && tw < e) continue;  // an inside edge: once, from its smaller halfedge
            // Without walking: an inside edge needs two gaps in its fan to
            // remove anything; a contour edge none when its only gap is the
            // far triangle's tetrahedron, the last of the fan.
            const std::uint32_t gaps = (is_lower ? gaps_lo_ : gaps_hi_)[e];
            const std::vector<std::uint32_t>& carrier = is_lower ? slab_.t1_of_lower : slab_.t2_of_upper;
            if (gaps == 0 || (!contour && gaps == 1) ||
                (contour && tw != kNone && gaps == 1 && !kept_[carrier[tw / 3]])) {
                dirty[e] = 0;
                if (tw != kNone) dirty[tw] = 0;
                continue;
            }
            edge_fan(t, is_lower, e);
            std::size_t first_gap = fan_.size(), last_gap = fan_.size();
            for (std::size_t k = 0; k < fan_.size(); ++k)
                if (!kept_[fan_[k]]) {
                    if (first_gap == fan_.size()) first_gap = k;
                    last_gap = k;
                }
            if (first_gap != fan_.size()) {
                const std::size_t end = contour ? fan_.size() : last_gap;
                for (std::size_t k = first_gap; k < end; ++k)
                    if (kept_[fan_[k]] && slab_.tets[fan_[k]].kind == TetKind::T12) {
                        remove(fan_[k]);
                        ++removed;
                    }
            }
            dirty[e] = 0;  // examining it again now would change nothing
            if (tw != kNone) dirty[tw] = 0;
        }
        return removed;
    }

    /// Rule 5: returns how many kept tetrahedra it removed.
    std::uint32_t rule5() {
        // Surface faces of the current solid, keyed by their cross edges.
        uses_.clear();
        for (std::uint32_t i = 0; i < n_; ++i) {
            if (!kept_[i]) continue;
            const SlabTet& t = slab_.tets[i];
            for (int f = 0; f < 4; ++f) {
                if (t.nbr[f] != kNone && kept_[t.nbr[f]]) continue;
                const std::array<std::uint32_t, 3> tri = detail::outward_face(t, f);
                if (detail::planar_face(tri, nlo_)) continue;
                for (int k = 0; k < 3; ++k) {
                    std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
                    if ((a < nlo_) == (b < nlo_)) continue;  // a slice edge: rule 4's business
                    if (a > b) std::swap(a, b);
                    uses_.push_back({(static_cast<std::uint64_t>(a) << 32) | b, i});
                }
            }
        }
        std::sort(uses_.begin(), uses_.end(), [](const Use& x, const Use& y) {
            return x.edge < y.edge || (x.edge == y.edge && x.tet < y.tet);
        });
        std::uint32_t removed = 0;
        for (std::size_t i = 0; i < uses_.size();) {
            std::size_t j = i;
            while (j < uses_.size() && uses_[j].edge == uses_[i].edge) ++j;
            const std::size_t count = j - i;
            const std::uint32_t start = uses_[i].tet;
            const std::uint64_t edge = uses_[i].edge;
            i = j;
            if (count <= 2 || !kept_[start]) continue;
            removed += split_cross_edge_fan(start, edge);
        }
        return removed;
    }

    /// Rule 5 at one cross edge used more than twice, around tetrahedron
    /// start: keeps one run of kept tetrahedra (the one holding a T1/T2,
    /// else the largest), removes the others; returns how many.
    std::uint32_t split_cross_edge_fan(std::uint32_t start, std::uint64_t edge) {
        bool closed = false;
        std::vector<std::uint32_t>& fan = fan_;
        cross_edge_fan(slab_, start, static_cast<std::uint32_t>(edge >> 32),
                       static_cast<std::uint32_t>(edge & 0xffffffffu), fan, closed);
        // Runs of kept tetrahedra; a closed fan starts at a kept one, so a
        // run that wraps around is the first and the last joined.
        std::vector<std::pair<std::size_t, std::size_t>> runs;  // [begin, end)
        for (std::size_t k = 0; k < fan.size();) {
            if (!kept_[fan[k]]) {
                ++k;
                continue;
            }
            std::size_t e = k;
            while (e < fan.size() && kept_[fan[e]]) ++e;
            runs.push_back({k, e});
            k = e;
        }
        if (closed && runs.size() > 1 && runs.back().second == fan.size()) {
            runs.front().first = runs.back().first;  // wraps: mark by a begin > end
            runs.pop_back();
        }
        if (runs.size() <= 1) return 0;
        auto run_tets = [&](const std::pair<std::size_t, std::size_t>& r) {
            std::vector<std::uint32_t> out;
            // [begin, end), or [begin, size) + [0, end) for the run that
            // wraps; end == size is the end of the fan, not index 0 (an
            // open fan's last run: the first version looped forever there).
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
            for (std::uint32_t t : tets) covers |= slab_.tets[t].kind != TetKind::T12;
            if ((covers && !best_covers) || (covers == best_covers && tets.size() > best_size)) {
                keeper = r;
                best_size = tets.size();
                best_covers = covers;
            }
        }
        std::uint32_t removed = 0;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            if (r == keeper) continue;
            for (std::uint32_t t : run_tets(runs[r]))
                if (kept_[t]) {  // a T1/T2 removed here leaves its triangle to a cap
                    remove(t);
                    ++removed;
                }
        }
        return removed;
    }

    /// A surface face's cross edge (smaller vertex << 32 | larger) and its tetrahedron.
    struct Use {
        std::uint64_t edge;
        std::uint32_t tet;
    };

    const SliceTriangulation& lo_;
    const SliceTriangulation& hi_;
    const SlabTetrahedra& slab_;
    SlabSurface& out_;
    std::vector<std::uint8_t>& kept_;
    const std::uint32_t n_, nlo_;
    std::vector<std::uint8_t> dirty_lo_, dirty_hi_;  ///< per halfedge: due for rule 4
    std::vector<std::uint32_t> gaps_lo_, gaps_hi_;   ///< per halfedge: removed tetrahedra in its fan
    std::vector<std::uint32_t> comp_;                 ///< rule 3: search that reached a tetrahedron
    std::vector<std::uint32_t> stack_, members_, fan_;
    std::vector<Use> uses_;  ///< rule 5
};

}  // namespace

namespace detail {

void eliminate(const SliceTriangulation& lower, const SliceTriangulation& upper,
               const SlabTetrahedra& slab, SlabSurface& out) {
    Eliminator(lower, upper, slab, out).run();
}

}  // namespace detail
}  // namespace cmbg
