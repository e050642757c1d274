// compare_distance.cpp — surface distances of compare(): deterministic
// area-weighted sampling of a triangle mesh and nearest-triangle queries
// through a uniform grid (see compare.hpp for the definitions and the cost).
//
// Grid: the mesh's bounding box in cubic cells of side h, initially the mean
// triangle extent (largest side of its box), at most kMaxCellsPerAxis per
// axis; h grows until the (cell, triangle) entries of the triangles' boxes
// fit kEntriesPerTriangle per triangle and the cells kCellsPerTriangle per
// triangle (memory O(F)). A query starts at the cell nearest the point and
// visits the cells at Chebyshev ring distance 0, 1, 2, ...; after ring k the
// triangles not yet seen all lie outside the block of cells within k, so
// their distance is at least the distance from the point to the nearest
// face of that block that is not the grid's own boundary: the query stops
// when the nearest triangle found is no farther.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "compare_internal.hpp"

namespace cmbg {
namespace {

constexpr int kMaxCellsPerAxis = 256;
constexpr std::uint64_t kEntriesPerTriangle = 16;
constexpr std::uint64_t kCellsPerTriangle = 8;
constexpr std::uint64_t kMinCells = 64;
constexpr double kCellGrowth = 1.5;

Point3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Point3 cross(const Point3& a, const Point3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Point3 along(const Point3& a, const Point3& d, double t) {
    return {a.x + t * d.x, a.y + t * d.y, a.z + t * d.z};
}
double dist(const Point3& a, const Point3& b) {
    const Point3 d = sub(a, b);
    return std::sqrt(dot(d, d));
}

/// The splitmix64 step (a local generator: no global state).
std::uint64_t splitmix(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// A uniform double in [0, 1).
double uniform(std::uint64_t& s) {
    constexpr int kMantissaShift = 11;
    return static_cast<double>(splitmix(s) >> kMantissaShift) * 0x1p-53;
}

/// The cell index range of [lo, hi] along one axis.
void cell_range(double lo, double hi, double origin, double h, int n, int& a, int& b) {
    a = std::clamp(static_cast<int>(std::floor((lo - origin) / h)), 0, n - 1);
    b = std::clamp(static_cast<int>(std::floor((hi - origin) / h)), 0, n - 1);
}

}  // namespace

namespace detail {

double triangle_area(const Point3& a, const Point3& b, const Point3& c) {
    const Point3 n = cross(sub(b, a), sub(c, a));
    return 0.5 * std::sqrt(dot(n, n));
}

std::vector<Point3> sample_surface(const TriangleMesh& mesh, std::uint32_t count,
                                   std::uint64_t seed) {
    std::vector<Point3> out(mesh.vertices);
    std::vector<double> cumulative(mesh.triangles.size());
    double total = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        total += triangle_area(mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                               mesh.vertices[tri[2]]);
        cumulative[t] = total;
    }
    if (!(total > 0)) return out;
    std::uint64_t s = seed;
    for (std::uint32_t k = 0; k < count; ++k) {
        const double u = uniform(s) * total;
        std::size_t t = static_cast<std::size_t>(
            std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
        t = std::min(t, cumulative.size() - 1);
        const auto& tri = mesh.triangles[t];
        // Uniform on the triangle: (1 - sqrt(r1), sqrt(r1) (1 - r2), sqrt(r1) r2).
        const double r1 = std::sqrt(uniform(s)), r2 = uniform(s);
        const Point3& a = mesh.vertices[tri[0]];
        const Point3& b = mesh.vertices[tri[1]];
        const Point3& c = mesh.vertices[tri[2]];
        const double wa = 1 - r1, wb = r1 * (1 - r2), wc = r1 * r2;
        out.push_back({wa * a.x + wb * b.x + wc * c.x, wa * a.y + wb * b.y + wc * c.y,
                       wa * a.z + wb * b.z + wc * c.z});
    }
    return out;
}

TriangleGrid::TriangleGrid(const TriangleMesh& mesh) : mesh_(mesh) {
    const std::size_t nt = mesh.triangles.size();
    seen_.assign(nt, kNone);
    if (nt == 0) return;
    double extent_sum = 0.0;
    for (const auto& tri : mesh.triangles) {
        double tlo[3], thi[3];
        for (int a = 0; a < 3; ++a) tlo[a] = thi[a] = coord(mesh.vertices[tri[0]], a);
        for (std::uint32_t v : tri)
            for (int a = 0; a < 3; ++a) {
                tlo[a] = std::min(tlo[a], coord(mesh.vertices[v], a));
                thi[a] = std::max(thi[a], coord(mesh.vertices[v], a));
                lo_[a] = std::min(lo_[a], tlo[a]);
                hi_[a] = std::max(hi_[a], thi[a]);
            }
        extent_sum += std::max({thi[0] - tlo[0], thi[1] - tlo[1], thi[2] - tlo[2]});
    }
    const double span = std::max({hi_[0] - lo_[0], hi_[1] - lo_[1], hi_[2] - lo_[2]});
    h_ = std::max(extent_sum / static_cast<double>(nt), span / kMaxCellsPerAxis);
    if (!(h_ > 0)) h_ = 1.0;  // all triangles at one point
    for (;;) {
        std::uint64_t cells = 1;
        for (int a = 0; a < 3; ++a) {
            n_[a] = std::max(1, static_cast<int>(std::floor((hi_[a] - lo_[a]) / h_)) + 1);
            cells *= static_cast<std::uint64_t>(n_[a]);
        }
        std::uint64_t entries = 0;
        for (const auto& tri : mesh.triangles) {
            std::uint64_t e = 1;
            for (int a = 0; a < 3; ++a) {
                int i0, i1;
                triangle_cells(tri, a, i0, i1);
                e *= static_cast<std::uint64_t>(i1 - i0 + 1);
            }
            entries += e;
        }
        if ((entries <= kEntriesPerTriangle * nt && cells <= kCellsPerTriangle * nt + kMinCells) ||
            (n_[0] == 1 && n_[1] == 1 && n_[2] == 1))
            break;
        h_ *= kCellGrowth;
    }
    const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    begin_.assign(cells + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<std::uint32_t> fill;
        if (pass == 1) {
            for (std::size_t c = 0; c < cells; ++c) begin_[c + 1] += begin_[c];
            items_.resize(begin_[cells]);
            fill.assign(begin_.begin(), begin_.end() - 1);
        }
        for (std::uint32_t t = 0; t < nt; ++t) {
            int r[3][2];
            for (int a = 0; a < 3; ++a) triangle_cells(mesh.triangles[t], a, r[a][0], r[a][1]);
            for (int z = r[2][0]; z <= r[2][1]; ++z)
                for (int y = r[1][0]; y <= r[1][1]; ++y)
                    for (int x = r[0][0]; x <= r[0][1]; ++x) {
                        const std::size_t c = cell_index(x, y, z);
                        if (pass == 0) ++begin_[c + 1];
                        else items_[fill[c]++] = t;
                    }
        }
    }
}

double TriangleGrid::coord(const Point3& p, int axis) {
    return axis == 0 ? p.x : axis == 1 ? p.y : p.z;
}

void TriangleGrid::triangle_cells(const std::array<std::uint32_t, 3>& tri, int axis, int& a,
                                  int& b) const {
    double lo = coord(mesh_.vertices[tri[0]], axis), hi = lo;
    for (std::uint32_t v : tri) {
        lo = std::min(lo, coord(mesh_.vertices[v], axis));
        hi = std::max(hi, coord(mesh_.vertices[v], axis));
    }
    cell_range(lo, hi, lo_[axis], h_, n_[axis], a, b);
}

std::size_t TriangleGrid::cell_index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * n_[1] + y) * n_[0] + x;
}

double TriangleGrid::nearest(const Point3& p) {
    const double inf = std::numeric_limits<double>::infinity();
    if (mesh_.triangles.empty()) return inf;
    ++query_;
    int c[3];
    for (int a = 0; a < 3; ++a) cell_range(coord(p, a), coord(p, a), lo_[a], h_, n_[a], c[a], c[a]);
    double best = inf;
    for (int k = 0;; ++k) {
        int lo[3], hi[3];
        bool covers = true;
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::max(0, c[a] - k);
            hi[a] = std::min(n_[a] - 1, c[a] + k);
            covers = covers && lo[a] == 0 && hi[a] == n_[a] - 1;
        }
        // Ring k: the cells of the block at Chebyshev distance exactly k
        // (whole rows where y or z is on the ring, else the two end cells).
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y) {
                const bool full = std::abs(z - c[2]) == k || std::abs(y - c[1]) == k;
                if (full) {
                    for (int x = lo[0]; x <= hi[0]; ++x) visit(p, cell_index(x, y, z), best);
                } else {
                    if (c[0] - k >= 0) visit(p, cell_index(c[0] - k, y, z), best);
                    if (c[0] + k < n_[0]) visit(p, cell_index(c[0] + k, y, z), best);
                }
            }
        if (covers) return best;
        double bound = inf;
        for (int a = 0; a < 3; ++a) {
            if (lo[a] > 0) bound = std::min(bound, coord(p, a) - (lo_[a] + lo[a] * h_));
            if (hi[a] < n_[a] - 1) bound = std::min(bound, lo_[a] + (hi[a] + 1) * h_ - coord(p, a));
        }
        if (best <= std::max(0.0, bound)) return best;
    }
}

void TriangleGrid::visit(const Point3& p, std::size_t cell, double& best) {
    for (std::uint32_t i = begin_[cell]; i < begin_[cell + 1]; ++i) {
        const std::uint32_t t = items_[i];
        if (seen_[t] == query_) continue;
        seen_[t] = query_;
        const auto& tri = mesh_.triangles[t];
        best = std::min(best, point_triangle_distance(p, mesh_.vertices[tri[0]],
                                                      mesh_.vertices[tri[1]],
                                                      mesh_.vertices[tri[2]]));
    }
}

DirectedDistance directed_distance(const std::vector<Point3>& samples, TriangleGrid& target) {
    DirectedDistance d;
    if (samples.empty()) return d;
    double sum = 0.0;
    for (const Point3& p : samples) {
        const double x = target.nearest(p);
        d.max = std::max(d.max, x);
        sum += x;
    }
    d.mean = sum / static_cast<double>(samples.size());
    return d;
}

}  // namespace detail

double point_triangle_distance(const Point3& p, const Point3& a, const Point3& b,
                               const Point3& c) {
    // Voronoi regions of the triangle's corners, edges and face (Ericson,
    // Real-Time Collision Detection, 5.1.5), with barycentric parameters.
    const Point3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return dist(p, a);
    const Point3 bp = sub(p, b);
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return dist(p, b);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double den = d1 - d3;
        return dist(p, along(a, ab, den > 0 ? d1 / den : 0.0));
    }
    const Point3 cp = sub(p, c);
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return dist(p, c);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double den = d2 - d6;
        return dist(p, along(a, ac, den > 0 ? d2 / den : 0.0));
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double den = (d4 - d3) + (d5 - d6);
        return dist(p, along(b, sub(c, b), den > 0 ? (d4 - d3) / den : 0.0));
    }
    const double sum = va + vb + vc;
    if (!(sum != 0)) {  // degenerate (collinear) triangle: its nearest corner
        return std::min({dist(p, a), dist(p, b), dist(p, c)});
    }
    const double v = vb / sum, w = vc / sum;
    const Point3 q{a.x + ab.x * v + ac.x * w, a.y + ab.y * v + ac.y * w,
                   a.z + ab.z * v + ac.z * w};
    return dist(p, q);
}

}  // namespace cmbg
