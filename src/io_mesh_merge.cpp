// io_mesh_merge.cpp — merge_coincident_vertices (mesh_io.hpp): vertices of
// exactly equal coordinates (-0 == +0, brep's point order) become one, by
// a sort of the vertex indices by coordinates, O(V log V + F).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "brep_internal.hpp"
#include "cmbg/mesh_io.hpp"

namespace cmbg {

std::uint32_t merge_coincident_vertices(TriangleMesh& mesh) {
    const std::size_t n = mesh.vertices.size();
    std::vector<std::uint32_t> order(n);
    for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
    const std::vector<Point3>& v = mesh.vertices;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        if (detail::point_less(v[a], v[b])) return true;
        if (detail::point_less(v[b], v[a])) return false;
        return a < b;
    });
    // Each vertex's leader: the lowest index with its coordinates.
    std::vector<std::uint32_t> leader(n);
    for (std::size_t i = 0; i < n; ++i)
        leader[order[i]] = (i > 0 && detail::point_same(v[order[i]], v[order[i - 1]]))
                               ? leader[order[i - 1]]
                               : order[i];
    // Survivors keep their relative order.
    std::vector<std::uint32_t> id(n, kNone);
    std::vector<Point3> kept;
    for (std::uint32_t i = 0; i < n; ++i)
        if (leader[i] == i) {
            id[i] = static_cast<std::uint32_t>(kept.size());
            kept.push_back(v[i]);
        }
    for (auto& t : mesh.triangles)
        for (std::uint32_t& c : t)
            if (c < n) c = id[leader[c]];  // out-of-range indices stay (check() reports them)
    const std::uint32_t removed = static_cast<std::uint32_t>(n - kept.size());
    mesh.vertices = std::move(kept);
    return removed;
}

}  // namespace cmbg
