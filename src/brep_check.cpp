// brep_check.cpp — check(): the B-Rep report of a triangle mesh (brep.hpp).
//
// Definitions used (all combinatorial, on vertex indices):
//   - boundary edge: one face; non-manifold edge: more than two faces;
//   - inconsistent edge: used by two or more faces, but not equally often
//     in each direction (a two-face edge must be a->b once and b->a once);
//   - fans of a vertex: its corners, joined when their faces share an edge
//     at that vertex (any edge, also a non-manifold one, so that a vertex on
//     a non-manifold edge is not double-counted as pinched); a vertex whose
//     corners form more than one fan is pinched;
//   - components: faces joined through shared edges (two solids touching at
//     one vertex are two components; a vertex may belong to several);
//   - Euler characteristic V - E + F per component, counting the vertices
//     and edges its faces use; genus (2 - chi) / 2 for closed, manifold,
//     orientable components (orientable: the faces can be flipped so that
//     every two-face edge becomes consistent; decided by a union-find with
//     parity over the two-face edges).
// Degenerate triangles are decided exactly: repeated indices, or the three
// coordinate-plane projections (the components of the normal) all collinear.
// The topology half of the report is built in brep_topology.cpp.
#include <algorithm>

#include "brep_check_internal.hpp"
#include "cmbg/brep.hpp"
#include "cmbg/predicates.hpp"

namespace cmbg {
namespace {

/// Projection of a point to the coordinate plane yz.
Point2 proj_yz(const Point3& p) { return {p.y, p.z}; }
/// Projection of a point to the coordinate plane zx.
Point2 proj_zx(const Point3& p) { return {p.z, p.x}; }
/// Projection of a point to the coordinate plane xy.
Point2 proj_xy(const Point3& p) { return {p.x, p.y}; }

/// Whether all indices of triangle t are valid vertex indices.
bool in_range(const TriangleMesh& mesh, std::uint32_t t) {
    for (std::uint32_t v : mesh.triangles[t])
        if (v >= mesh.vertices.size()) return false;
    return true;
}

}  // namespace

bool is_degenerate(const TriangleMesh& mesh, std::uint32_t t) {
    const auto& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) return true;
    if (!in_range(mesh, t)) return false;  // invalid, reported separately
    const Point3& a = mesh.vertices[tri[0]];
    const Point3& b = mesh.vertices[tri[1]];
    const Point3& c = mesh.vertices[tri[2]];
    return orient2d(proj_yz(a), proj_yz(b), proj_yz(c)) == Sign::Zero &&
           orient2d(proj_zx(a), proj_zx(b), proj_zx(c)) == Sign::Zero &&
           orient2d(proj_xy(a), proj_xy(b), proj_xy(c)) == Sign::Zero;
}

double signed_volume(const TriangleMesh& mesh) {
    const Point3 r = detail::volume_apex(mesh);
    double v = 0.0;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        if (!in_range(mesh, t)) continue;
        const auto& tri = mesh.triangles[t];
        v += detail::cone_volume(r, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    }
    return v;
}

MeshReport check(const TriangleMesh& mesh, const CheckOptions& options) {
    MeshReport rep = detail::check_topology(mesh, 1);
    if (options.self_intersections) rep.self_intersections = find_self_intersections(mesh);
    return rep;
}

namespace detail {

/// The cone volume of brep_check_internal.hpp: one 3x3 determinant.
double cone_volume(const Point3& r, const Point3& a, const Point3& b, const Point3& c) {
    const double ax = a.x - r.x, ay = a.y - r.y, az = a.z - r.z;
    const double bx = b.x - r.x, by = b.y - r.y, bz = b.z - r.z;
    const double cx = c.x - r.x, cy = c.y - r.y, cz = c.z - r.z;
    return (ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx)) / 6.0;
}

/// The bounding-box centre of brep_check_internal.hpp.
Point3 volume_apex(const TriangleMesh& mesh) {
    if (mesh.vertices.empty()) return {};
    Point3 lo = mesh.vertices[0], hi = mesh.vertices[0];
    for (const Point3& p : mesh.vertices) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return {0.5 * lo.x + 0.5 * hi.x, 0.5 * lo.y + 0.5 * hi.y, 0.5 * lo.z + 0.5 * hi.z};
}

}  // namespace detail

}  // namespace cmbg
