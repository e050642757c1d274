// test_brep_factories.hpp — tiny meshes with known topology for the brep and
// mesh_io tests: every factory builds outward-oriented closed surfaces whose
// genus, component count and volume are known independently of cmbg.
#pragma once

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "cmbg/brep.hpp"

namespace testmesh {

using cmbg::Point3;
using cmbg::TriangleMesh;
using Tri = std::array<std::uint32_t, 3>;

/// Whether two meshes have the same vertices and triangles, bit for bit.
inline bool same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
    if (a.triangles != b.triangles || a.vertices.size() != b.vertices.size()) return false;
    for (std::size_t v = 0; v < a.vertices.size(); ++v)
        if (a.vertices[v].x != b.vertices[v].x || a.vertices[v].y != b.vertices[v].y ||
            a.vertices[v].z != b.vertices[v].z)
            return false;
    return true;
}

/// Unit right tetrahedron (0,0,0), e_x, e_y, e_z, outward; volume 1/6.
inline TriangleMesh tetrahedron(Point3 o = {0, 0, 0}, double s = 1.0) {
    TriangleMesh m;
    m.vertices = {o, {o.x + s, o.y, o.z}, {o.x, o.y + s, o.z}, {o.x, o.y, o.z + s}};
    m.triangles = {Tri{0, 2, 1}, Tri{0, 1, 3}, Tri{0, 3, 2}, Tri{1, 2, 3}};
    return m;
}

/// Appends the triangles of mesh b to a (b's indices shifted).
inline void append(TriangleMesh& a, const TriangleMesh& b) {
    const std::uint32_t off = static_cast<std::uint32_t>(a.vertices.size());
    a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (Tri t : b.triangles) a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
}

/// Octahedron with vertices +-e_i, outward; volume 4/3.
inline TriangleMesh octahedron() {
    TriangleMesh m;
    m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    // Each face: one of +-x, +-y, +-z; (x, y, z) counter-clockwise from outside.
    for (std::uint32_t sx = 0; sx < 2; ++sx)
        for (std::uint32_t sy = 0; sy < 2; ++sy)
            for (std::uint32_t sz = 0; sz < 2; ++sz) {
                Tri t{sx, 2 + sy, 4 + sz};
                if ((sx + sy + sz) % 2 == 1) std::swap(t[1], t[2]);
                m.triangles.push_back(t);
            }
    return m;
}

/// The boundary of a set of unit voxels (integer cells), outward, vertices
/// on the integer lattice shared by index. Each exposed voxel face is two
/// triangles. Its volume is the voxel count; its topology that of the set.
inline TriangleMesh voxels(const std::set<std::tuple<int, int, int>>& cells) {
    TriangleMesh m;
    std::map<std::tuple<int, int, int>, std::uint32_t> index;
    auto vid = [&](int x, int y, int z) {
        auto [it, fresh] = index.emplace(std::make_tuple(x, y, z), 0u);
        if (fresh) {
            it->second = static_cast<std::uint32_t>(m.vertices.size());
            m.vertices.push_back({double(x), double(y), double(z)});
        }
        return it->second;
    };
    for (const auto& [x, y, z] : cells) {
        for (int axis = 0; axis < 3; ++axis)
            for (int dir = -1; dir <= 1; dir += 2) {
                int n[3] = {x, y, z};
                n[axis] += dir;
                if (cells.count({n[0], n[1], n[2]})) continue;
                // Face corners: the axis coordinate fixed, the other two (u, w) around.
                const int u = (axis + 1) % 3, w = (axis + 2) % 3;
                int base[3] = {x, y, z};
                if (dir > 0) base[axis] += 1;
                std::uint32_t q[4];
                const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
                for (int k = 0; k < 4; ++k) {
                    int c[3] = {base[0], base[1], base[2]};
                    c[u] += du[k];
                    c[w] += dw[k];
                    q[k] = vid(c[0], c[1], c[2]);
                }
                // (u, w, axis) is right-handed: counter-clockwise in (u, w) faces +axis.
                if (dir > 0) {
                    m.triangles.push_back({q[0], q[1], q[2]});
                    m.triangles.push_back({q[0], q[2], q[3]});
                } else {
                    m.triangles.push_back({q[0], q[2], q[1]});
                    m.triangles.push_back({q[0], q[3], q[2]});
                }
            }
    }
    return m;
}

/// Unit cube [0,1]^3 (12 triangles).
inline TriangleMesh cube() { return voxels({{0, 0, 0}}); }

/// Torus of n x m quads (n around the axis, m around the tube), each split
/// into two triangles, outward; radii R > r.
inline TriangleMesh torus(std::uint32_t n, std::uint32_t m, double R = 2.0, double r = 1.0,
                          Point3 centre = {0, 0, 0}) {
    TriangleMesh t;
    const double kTwoPi = 6.283185307179586;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < m; ++j) {
            const double phi = kTwoPi * i / n, theta = kTwoPi * j / m;
            t.vertices.push_back({centre.x + (R + r * std::cos(theta)) * std::cos(phi),
                                  centre.y + (R + r * std::cos(theta)) * std::sin(phi),
                                  centre.z + r * std::sin(theta)});
        }
    auto id = [&](std::uint32_t i, std::uint32_t j) { return (i % n) * m + (j % m); };
    // d/dphi x d/dtheta points outward, so (i,j) (i+1,j) (i+1,j+1) is counter-clockwise.
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < m; ++j) {
            t.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            t.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return t;
}

/// A 3 x 5 x 1 voxel slab with two square holes: a double torus (genus 2), volume 13.
inline TriangleMesh double_torus() {
    std::set<std::tuple<int, int, int>> cells;
    for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 5; ++y)
            if (!(x == 1 && (y == 1 || y == 3))) cells.insert({x, y, 0});
    return voxels(cells);
}

}  // namespace testmesh
