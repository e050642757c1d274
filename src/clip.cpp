// clip.cpp — the public facade of the clipper (clip.hpp) and phase 5:
// sorting result rings into polygons with holes; the result checker.
//
// Assembly decides on OUTPUT coordinates (exact predicates on them): a ring
// whose exact orientation is positive is an outer, negative a hole. A hole
// belongs to the innermost outer that contains it, tested with locate() on
// a vertex of the hole that is not on the outer (rings of a result may
// touch at isolated vertices); innermost = smallest area among the
// containing outers, which are nested.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "cmbg/clip.hpp"
#include "clip_internal.hpp"

namespace cmbg {
namespace detail::clip {
namespace {

/// Is box inner inside box outer (closed)?
bool box_inside(const Box2& inner, const Box2& outer) {
    return outer.lo.x <= inner.lo.x && inner.hi.x <= outer.hi.x && outer.lo.y <= inner.lo.y &&
           inner.hi.y <= outer.hi.y;
}

/// Does the simple ring `outer` contain the ring `inner` (which does not
/// cross it)? Decided by the first vertex of inner not on outer.
bool ring_contains(const Ring& outer, const Ring& inner) {
    for (const Point2& p : inner) {
        const Location2 l = locate(outer, p);
        if (l != Location2::Boundary) return l == Location2::Inside;
    }
    // Every vertex on outer: decide by an edge midpoint (a constructed point;
    // only reachable for rings that share all their vertices).
    const Point2 m{0.5 * (inner[0].x + inner[1].x), 0.5 * (inner[0].y + inner[1].y)};
    return locate(outer, m) == Location2::Inside;
}

/// Box of the outer rings (which contain everything else).
Box2 outer_box(Polys r) {
    Box2 box;
    for (const PolygonWithHoles& p : r) box.add(bounding_box(p.outer));
    return box;
}

/// Do the regions' boxes share a point? If not, no boundary can meet.
bool boxes_meet(Polys a, Polys b) {
    const Box2 x = outer_box(a), y = outer_box(b);
    return !x.empty() && !y.empty() && x.lo.x <= y.hi.x && y.lo.x <= x.hi.x &&
           x.lo.y <= y.hi.y && y.lo.y <= x.hi.y;
}

/// The whole pipeline for one boolean operation.
Region run(Op op, Polys a, Polys b) {
    if (!boxes_meet(a, b)) {  // disjoint: the answer is a copy of the inputs
        Region out;
        if (op != Op::Intersection) out.assign(a.begin(), a.end());
        if (op == Op::Union) out.insert(out.end(), b.begin(), b.end());
        return out;
    }
    const Arrangement g = build_arrangement(a, b);
    const Classified c = classify(g);
    return assemble(walk(g, c, op));
}

}  // namespace

Region assemble(std::vector<Ring> rings) {
    std::vector<Index> outers, holes;
    for (Index i = 0; i < rings.size(); ++i) {
        const Sign s = ring_orientation(rings[i]);
        if (s == Sign::Positive) outers.push_back(i);
        if (s == Sign::Negative) holes.push_back(i);
    }
    std::vector<Box2> box(rings.size());
    std::vector<double> size(rings.size());
    for (Index i = 0; i < rings.size(); ++i) {
        box[i] = bounding_box(rings[i]);
        size[i] = std::fabs(signed_area(rings[i]));
    }
    Region out(outers.size());
    for (std::size_t k = 0; k < outers.size(); ++k) out[k].outer = std::move(rings[outers[k]]);
    for (const Index h : holes) {
        std::size_t best = outers.size();
        for (std::size_t k = 0; k < outers.size(); ++k) {
            const Index o = outers[k];
            if (!box_inside(box[h], box[o])) continue;
            if (best != outers.size() && size[o] >= size[outers[best]]) continue;
            if (ring_contains(out[k].outer, rings[h])) best = k;
        }
        assert(best != outers.size());  // every hole of a result has an outer
        if (best != outers.size()) out[best].holes.push_back(std::move(rings[h]));
    }
    return out;
}

}  // namespace detail::clip

using detail::clip::Op;

using detail::clip::view;

Region intersect(const Region& a, const Region& b) {
    return detail::clip::run(Op::Intersection, view(a), view(b));
}

Region intersect(const PolygonWithHoles& a, const PolygonWithHoles& b) {
    return detail::clip::run(Op::Intersection, view(a), view(b));
}

Region unite(const Region& a, const Region& b) {
    return detail::clip::run(Op::Union, view(a), view(b));
}

Region subtract(const Region& a, const Region& b) {
    return detail::clip::run(Op::Difference, view(a), view(b));
}

namespace detail::clip {
namespace {

/// Area of a ∩ b from the kept pieces, without walking.
double overlap(Polys a, Polys b) {
    if (!boxes_meet(a, b)) return 0.0;
    const Arrangement g = build_arrangement(a, b);
    const Classified c = classify(g);
    return kept_area(g, c, Op::Intersection);
}

}  // namespace
}  // namespace detail::clip

double overlap_area(const Region& a, const Region& b) {
    // Green's sum of a sliver can round below zero; an area cannot.
    return std::max(0.0, detail::clip::overlap(view(a), view(b)));
}

double overlap_area(const PolygonWithHoles& a, const PolygonWithHoles& b) {
    // Green's sum of a sliver can round below zero; an area cannot.
    return std::max(0.0, detail::clip::overlap(view(a), view(b)));
}

std::string check_clip_result(const Region& r) {
    auto ring_problem = [](const Ring& ring, Sign want, const std::string& what) -> std::string {
        if (ring.size() < 3) return what + " has fewer than 3 vertices";
        for (std::size_t i = 0; i < ring.size(); ++i) {
            const Point2 p = ring[i], q = ring[(i + 1) % ring.size()];
            if (!std::isfinite(p.x) || !std::isfinite(p.y))
                return what + " vertex " + std::to_string(i) + " is not finite";
            if (p == q) return what + " repeats vertex " + std::to_string(i);
        }
        if (ring_orientation(ring) != want)
            return what + (want == Sign::Positive ? " is not counter-clockwise"
                                                  : " is not clockwise");
        return {};
    };
    for (std::size_t k = 0; k < r.size(); ++k) {
        const std::string name = "polygon " + std::to_string(k);
        const PolygonWithHoles& poly = r[k];
        std::string e = ring_problem(poly.outer, Sign::Positive, name + " outer ring");
        if (!e.empty()) return e;
        for (std::size_t h = 0; h < poly.holes.size(); ++h) {
            const std::string hn = name + " hole " + std::to_string(h);
            e = ring_problem(poly.holes[h], Sign::Negative, hn);
            if (!e.empty()) return e;
            if (!detail::clip::ring_contains(poly.outer, poly.holes[h]))
                return hn + " is not inside its outer ring";
            for (std::size_t h2 = 0; h2 < poly.holes.size(); ++h2)
                if (h2 != h && detail::clip::ring_contains(poly.holes[h2], poly.holes[h]))
                    return hn + " lies inside hole " + std::to_string(h2);
        }
    }
    return {};
}

}  // namespace cmbg
