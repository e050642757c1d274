// slice.cpp — slice_mesh: parallel planes through a closed triangle mesh,
// contours linked through shared mesh edges (see slice.hpp for the plane
// placement, the nudging off vertices, the coordinate mapping and the
// orientation convention).
//
// Phases: (1) extent and plane heights, nudged off the sorted vertex
// coordinates; (2) per triangle, the planes strictly inside its range along
// the axis (binary search), as (plane, face) pairs sorted by plane; (3) per
// plane, walk the cycles of crossed faces: leave a face through its crossed
// halfedge, enter the face of that halfedge's twin, leave through its other
// crossed halfedge, until back at the start.
#include "cmbg/slice.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace cmbg {
namespace {

/// The three coordinates of p as (slice x, slice y, axis), cyclically (right-handed).
std::array<double, 3> mapped(const Point3& p, SliceAxis axis) {
    switch (axis) {
        case SliceAxis::X: return {p.y, p.z, p.x};
        case SliceAxis::Y: return {p.z, p.x, p.y};
        case SliceAxis::Z: break;
    }
    return {p.x, p.y, p.z};
}

/// A crossed halfedge of face f at height h: source below and target above, or the reverse.
bool crosses(const std::vector<std::array<double, 3>>& pts, const HalfedgeMesh& hm,
             HalfedgeId he, double h) {
    const double a = pts[hm.source(he).idx][2], b = pts[hm.target(he).idx][2];
    return (a < h) != (b < h);
}

/// The point where the edge of halfedge he meets the plane at h (interpolated
/// from the edge's lower endpoint, so both faces of the edge get the same point).
Point2 crossing_point(const std::vector<std::array<double, 3>>& pts, const HalfedgeMesh& hm,
                      HalfedgeId he, double h) {
    const std::array<double, 3>* lo = &pts[hm.source(he).idx];
    const std::array<double, 3>* hi = &pts[hm.target(he).idx];
    if ((*lo)[2] > (*hi)[2]) std::swap(lo, hi);
    const double t = (h - (*lo)[2]) / ((*hi)[2] - (*lo)[2]);
    return {(*lo)[0] + t * ((*hi)[0] - (*lo)[0]), (*lo)[1] + t * ((*hi)[1] - (*lo)[1])};
}

/// The crossed halfedge of face f other than skip (kNone: the one running
/// from below to above).
HalfedgeId exit_halfedge(const std::vector<std::array<double, 3>>& pts, const HalfedgeMesh& hm,
                         FaceId f, HalfedgeId skip, double h) {
    for (std::uint32_t i = 0; i < 3; ++i) {
        const HalfedgeId he = halfedge_of(f, i);
        if (!crosses(pts, hm, he, h) || he.idx == skip.idx) continue;
        if (skip.idx != kNone) return he;
        if (pts[hm.source(he).idx][2] < h) return he;
    }
    return {};
}

/// The error for a crossed edge without exactly two faces.
Error open_chain(const HalfedgeMesh& hm, HalfedgeId he, int plane, double h) {
    const EdgeId e{hm.edge[he.idx]};
    const std::uint32_t faces = e.idx == kNone ? 0 : hm.edge_valence(e);
    Location where;
    where.slice = plane;
    return make_error(ErrorCode::Unsupported, where,
                      "plane at " + std::to_string(h) + " crosses mesh edge (" +
                          std::to_string(hm.source(he).idx) + ", " +
                          std::to_string(hm.target(he).idx) + ") of face " +
                          std::to_string(face_of(he).idx) + ", which has " +
                          std::to_string(faces) +
                          " face(s), not 2: the cross-section is an open chain (mesh not "
                          "closed or not manifold there)");
}

/// Moves h up to the next double until it equals no value of sorted.
double nudge(double h, const std::vector<double>& sorted) {
    while (std::binary_search(sorted.begin(), sorted.end(), h))
        h = std::nextafter(h, std::numeric_limits<double>::infinity());
    return h;
}

/// The contours of one plane: every cycle of crossed faces, starting from
/// the smallest unvisited face index (deterministic).
Error walk_plane(const std::vector<std::array<double, 3>>& pts, const HalfedgeMesh& hm,
                 const std::uint32_t* faces, std::size_t n, int plane, double h,
                 std::vector<int>& stamp, Slice& slice) {
    for (std::size_t i = 0; i < n; ++i) {
        const FaceId start{faces[i]};
        if (stamp[start.idx] == plane) continue;
        Contour c;
        FaceId f = start;
        // Around a triangle the sign changes once each way, so a crossed
        // face always has one halfedge from below to above.
        HalfedgeId out = exit_halfedge(pts, hm, f, {}, h);
        assert(out.idx != kNone);
        for (;;) {
            stamp[f.idx] = plane;
            c.points.push_back(crossing_point(pts, hm, out, h));
            const HalfedgeId in{hm.twin[out.idx]};
            if (in.idx == kNone) return open_chain(hm, out, plane, h);
            f = face_of(in);
            if (f.idx == start.idx) break;
            if (stamp[f.idx] == plane) return open_chain(hm, out, plane, h);
            out = exit_halfedge(pts, hm, f, in, h);
            assert(out.idx != kNone);
        }
        slice.contours.push_back(std::move(c));
    }
    return {};
}

/// Phases (2) and (3) at the nudged, strictly increasing heights hs.
Result<Stack> cut_at(const TriangleMesh& mesh, const std::vector<std::array<double, 3>>& pts,
                     const std::vector<double>& hs) {
    Result<Stack> result;
    // (2) (plane, face) pairs: planes strictly inside each face's range.
    const HalfedgeMesh hm = build_halfedges(mesh);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> crossings;
    for (std::uint32_t f = 0; f < hm.face_count(); ++f) {
        const auto& t = mesh.triangles[f];
        double a = pts[t[0]][2], b = a;
        for (std::uint32_t v : t) {
            a = std::min(a, pts[v][2]);
            b = std::max(b, pts[v][2]);
        }
        auto first = std::upper_bound(hs.begin(), hs.end(), a);
        auto last = std::lower_bound(hs.begin(), hs.end(), b);
        for (auto it = first; it < last; ++it)
            crossings.emplace_back(static_cast<std::uint32_t>(it - hs.begin()), f);
    }
    std::sort(crossings.begin(), crossings.end());
    std::vector<std::uint32_t> faces(crossings.size());
    for (std::size_t i = 0; i < crossings.size(); ++i) faces[i] = crossings[i].second;
    // (3) per plane, the cycles.
    std::vector<int> stamp(hm.face_count(), -1);
    Stack& stack = result.value;
    stack.slices.resize(hs.size());
    std::size_t i = 0;
    for (std::size_t k = 0; k < hs.size(); ++k) {
        std::size_t j = i;
        while (j < crossings.size() && crossings[j].first == k) ++j;
        stack.slices[k].z = hs[k];
        for (std::size_t q = i; q < j; ++q)
            if (!hm.face_used(FaceId{faces[q]})) {
                Location where;
                where.slice = static_cast<int>(k);
                result.error = make_error(ErrorCode::Unsupported, where,
                                          "plane crosses degenerate triangle " +
                                              std::to_string(faces[q]) + " (repeated vertex)");
                return result;
            }
        const Error e = walk_plane(pts, hm, faces.data() + i, j - i, static_cast<int>(k), hs[k],
                                   stamp, stack.slices[k]);
        if (!e.ok()) {
            result.error = e;
            return result;
        }
        i = j;
    }
    return result;
}

/// Phase (1) without the heights: mapped coordinates and their sorted distinct
/// axis values; an error for an empty mesh, a non-finite coordinate, an
/// out-of-range index or a mesh without extent along the axis.
Error prepare(const TriangleMesh& mesh, SliceAxis axis, std::vector<std::array<double, 3>>& pts,
              std::vector<double>& sorted) {
    if (mesh.vertices.empty() || mesh.triangles.empty())
        return make_error(ErrorCode::InvalidArgument, {}, "empty mesh");
    pts.resize(mesh.vertices.size());
    sorted.resize(mesh.vertices.size());
    for (std::size_t v = 0; v < pts.size(); ++v) {
        pts[v] = mapped(mesh.vertices[v], axis);
        for (double x : pts[v])
            if (!std::isfinite(x)) {
                Location where;
                where.vertex = static_cast<int>(v);
                return make_error(ErrorCode::NonFinite, where, "mesh vertex coordinate not finite");
            }
        sorted[v] = pts[v][2];
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (std::uint32_t v : mesh.triangles[t])
            if (v >= pts.size())
                return make_error(ErrorCode::InvalidArgument, {},
                                  "triangle " + std::to_string(t) +
                                      " has an out-of-range vertex index");
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    if (!(sorted.front() < sorted.back()))
        return make_error(ErrorCode::InvalidArgument, {},
                          "mesh has no extent along the slicing axis");
    return {};
}

/// Nudges every height off the vertex values; an error when two coincide.
Error nudge_all(std::vector<double>& hs, const std::vector<double>& sorted) {
    for (std::size_t k = 0; k < hs.size(); ++k) {
        hs[k] = nudge(hs[k], sorted);
        if (k > 0 && !(hs[k - 1] < hs[k]))
            return make_error(ErrorCode::InvalidArgument, {},
                              "too many slices for the mesh's extent: planes " +
                                  std::to_string(k - 1) + " and " + std::to_string(k) +
                                  " coincide");
    }
    return {};
}

}  // namespace

std::vector<double> slice_heights(double lo, double hi, const SliceOptions& options) {
    std::vector<double> hs;
    const int n = options.count;
    const double extent = hi - lo;
    if (options.mid) {
        for (int k = 0; k + 1 < n; ++k) hs.push_back(lo + (k + 1) * extent / n);
    } else {
        constexpr double kHalf = 0.5;
        for (int k = 0; k < n; ++k) hs.push_back(lo + (k + kHalf) * extent / n);
    }
    return hs;
}

Result<Stack> slice_mesh(const TriangleMesh& mesh, const SliceOptions& options) {
    Result<Stack> result;
    const int min_count = options.mid ? 2 : 1;
    if (options.count < min_count || options.count > kMaxSliceCount) {
        result.error = make_error(ErrorCode::InvalidArgument, {},
                                  "slice count " + std::to_string(options.count) +
                                      " outside [" + std::to_string(min_count) + ", " +
                                      std::to_string(kMaxSliceCount) + "]");
        return result;
    }
    // (1) mapped coordinates, extent, nudged heights.
    std::vector<std::array<double, 3>> pts;
    std::vector<double> sorted;
    result.error = prepare(mesh, options.axis, pts, sorted);
    if (!result.error.ok()) return result;
    std::vector<double> hs = slice_heights(sorted.front(), sorted.back(), options);
    result.error = nudge_all(hs, sorted);
    if (!result.error.ok()) return result;
    return cut_at(mesh, pts, hs);
}

Result<Stack> slice_mesh_at(const TriangleMesh& mesh, const std::vector<double>& heights,
                            SliceAxis axis) {
    Result<Stack> result;
    if (heights.empty() || heights.size() > static_cast<std::size_t>(kMaxSliceCount)) {
        result.error = make_error(ErrorCode::InvalidArgument, {},
                                  "plane count " + std::to_string(heights.size()) +
                                      " outside [1, " + std::to_string(kMaxSliceCount) + "]");
        return result;
    }
    for (std::size_t k = 0; k < heights.size(); ++k)
        if (!std::isfinite(heights[k]) || (k > 0 && !(heights[k - 1] < heights[k]))) {
            Location where;
            where.slice = static_cast<int>(k);
            result.error = make_error(ErrorCode::InvalidArgument, where,
                                      "plane heights must be finite and strictly increasing");
            return result;
        }
    std::vector<std::array<double, 3>> pts;
    std::vector<double> sorted;
    result.error = prepare(mesh, axis, pts, sorted);
    if (!result.error.ok()) return result;
    std::vector<double> hs = heights;
    result.error = nudge_all(hs, sorted);
    if (!result.error.ok()) return result;
    return cut_at(mesh, pts, hs);
}

std::string check_sliced(const Stack& stack) {
    for (std::size_t k = 0; k < stack.slices.size(); ++k) {
        const Slice& s = stack.slices[k];
        if (!std::isfinite(s.z)) return "slice " + std::to_string(k) + ": z not finite";
        if (k > 0 && !(stack.slices[k - 1].z < s.z))
            return "slice " + std::to_string(k) + ": z not above the previous slice";
        for (std::size_t c = 0; c < s.contours.size(); ++c) {
            const Ring& r = s.contours[c].points;
            if (r.size() < 3)
                return "slice " + std::to_string(k) + ", contour " + std::to_string(c) +
                       ": fewer than 3 vertices";
            for (const Point2& p : r)
                if (!std::isfinite(p.x) || !std::isfinite(p.y))
                    return "slice " + std::to_string(k) + ", contour " + std::to_string(c) +
                           ": coordinate not finite";
        }
    }
    return "";
}

}  // namespace cmbg
