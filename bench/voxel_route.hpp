// voxel_route.hpp — the route people take instead of a contour method, as a
// baseline for bench_reconstruct: rasterize every slice into a pixel mask
// (even-odd scanline fill at pixel centres), stack the masks as voxel
// layers (one layer per slice, empty layers around: the cheapest version,
// no interpolation between slices, no smoothing), and extract the
// iso-surface 1/2 of the piecewise-linear field by marching tetrahedra on
// the Kuhn subdivision of every voxel cube (six tetrahedra along the main
// diagonal, the same split in every cube, so the surface is closed and
// manifold). Vertices sit at edge midpoints and are shared through per-edge
// id arrays of two layers at a time. Bench code, not library code.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cmbg/brep.hpp"
#include "cmbg/contour.hpp"

namespace bench {

/// The voxel route's output and its sizes.
struct VoxelResult {
    cmbg::TriangleMesh mesh;
    std::uint64_t voxels = 0;  ///< nx * ny * layers
    int nx = 0, ny = 0, layers = 0;
};

/// Mean edge length of the stack's contours (the pixel size that resolves
/// the detail the contours themselves carry).
inline double mean_edge_length(const cmbg::Stack& stack) {
    double sum = 0.0;
    std::uint64_t n = 0;
    for (const cmbg::Slice& s : stack.slices)
        for (const cmbg::Contour& c : s.contours)
            for (std::size_t i = 0; i < c.points.size(); ++i) {
                const cmbg::Point2 p = c.points[i], q = c.points[(i + 1) % c.points.size()];
                sum += std::hypot(q.x - p.x, q.y - p.y);
                ++n;
            }
    return n ? sum / static_cast<double>(n) : 1.0;
}

namespace voxel_detail {

/// Even-odd mask of one slice: mask[j * nx + i] for the pixel centred at
/// (x0 + (i + 0.5) h, y0 + (j + 0.5) h). Crossings of each row are bucketed
/// by a two-pass count, then sorted per row.
inline void rasterize(const cmbg::Slice& s, double x0, double y0, double h, int nx, int ny,
                      std::vector<std::uint8_t>& mask, std::vector<std::uint32_t>& start,
                      std::vector<double>& xs) {
    mask.assign(static_cast<std::size_t>(nx) * ny, 0);
    start.assign(static_cast<std::size_t>(ny) + 1, 0);
    auto rows = [&](cmbg::Point2 p, cmbg::Point2 q, int& a, int& b) {
        // rows whose centre y_c satisfies min < y_c <= max (half-open: a
        // vertex on a row centre is counted once)
        const double lo = std::min(p.y, q.y), hi = std::max(p.y, q.y);
        a = std::max(0, static_cast<int>(std::floor((lo - y0) / h - 0.5)) + 1);
        b = std::min(ny - 1, static_cast<int>(std::floor((hi - y0) / h - 0.5)));
    };
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) {
            for (int j = 0; j < ny; ++j) start[j + 1] += start[j];
            xs.resize(start[ny]);
        }
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (const cmbg::Contour& c : s.contours)
            for (std::size_t k = 0; k < c.points.size(); ++k) {
                const cmbg::Point2 p = c.points[k], q = c.points[(k + 1) % c.points.size()];
                int a, b;
                rows(p, q, a, b);
                for (int j = a; j <= b; ++j) {
                    const double yc = y0 + (j + 0.5) * h;
                    if ((p.y < yc) == (q.y < yc)) continue;  // rounding at the range ends
                    if (pass == 0) {
                        ++start[j + 1];
                    } else {
                        const double t = (yc - p.y) / (q.y - p.y);
                        xs[fill[j]++] = p.x + t * (q.x - p.x);
                    }
                }
            }
        if (pass == 0) continue;
        for (int j = 0; j < ny; ++j) {
            double* b = xs.data() + start[j];
            double* e = xs.data() + start[j + 1];
            std::sort(b, e);
            for (double* it = b; it + 1 < e; it += 2) {
                const int i0 = std::max(0, static_cast<int>(std::ceil((it[0] - x0) / h - 0.5)));
                const int i1 = std::min(nx - 1, static_cast<int>(std::floor((it[1] - x0) / h - 0.5)));
                for (int i = i0; i <= i1; ++i) mask[static_cast<std::size_t>(j) * nx + i] = 1;
            }
        }
    }
}

}  // namespace voxel_detail

/// Rasterizes the stack at pixel size h and extracts the marching-tetrahedra
/// surface. O(voxels + contour vertices · rows spanned).
inline VoxelResult voxel_route(const cmbg::Stack& stack, double h) {
    VoxelResult out;
    double xlo = 1e300, ylo = 1e300, xhi = -1e300, yhi = -1e300;
    for (const cmbg::Slice& s : stack.slices)
        for (const cmbg::Contour& c : s.contours)
            for (const cmbg::Point2& p : c.points) {
                xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x);
                ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
            }
    if (stack.slices.empty() || !(xhi >= xlo)) return out;
    // One empty pixel ring and one empty layer at each end close the surface.
    const double x0 = xlo - 1.5 * h, y0 = ylo - 1.5 * h;
    const int nx = static_cast<int>(std::ceil((xhi - x0) / h)) + 2;
    const int ny = static_cast<int>(std::ceil((yhi - y0) / h)) + 2;
    const int n = static_cast<int>(stack.slices.size());
    const int layers = n + 2;
    out.nx = nx, out.ny = ny, out.layers = layers;
    out.voxels = static_cast<std::uint64_t>(nx) * ny * layers;
    std::vector<double> z(layers);
    for (int k = 0; k < n; ++k) z[k + 1] = stack.slices[k].z;
    const double dz0 = n > 1 ? z[2] - z[1] : 1.0, dz1 = n > 1 ? z[n] - z[n - 1] : 1.0;
    z[0] = z[1] - dz0;
    z[layers - 1] = z[n] + dz1;

    const std::size_t plane = static_cast<std::size_t>(nx) * ny;
    std::vector<std::uint8_t> lower(plane, 0), upper;
    std::vector<std::uint32_t> start;
    std::vector<double> xs;
    // Edge vertex ids: directions with dz = 0 (+x, +y, +x+y) per corner of
    // the lower and the upper layer, dz = 1 (+z, +x+z, +y+z, +x+y+z) between.
    constexpr std::uint32_t kNo = ~0u;
    std::vector<std::uint32_t> flat_lo(3 * plane, kNo), flat_hi(3 * plane, kNo), rise(4 * plane, kNo);
    cmbg::TriangleMesh& mesh = out.mesh;
    // Kuhn tetrahedra: for each permutation of the axes, the path 0 -> e1 ->
    // e1 + e2 -> (1,1,1) through the cube's corners (bits x = 1, y = 2, z = 4).
    static constexpr int kPerm[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
    for (int k = 0; k + 1 < layers; ++k) {
        if (k + 1 <= n) voxel_detail::rasterize(stack.slices[k], x0, y0, h, nx, ny, upper, start, xs);
        else upper.assign(plane, 0);
        std::fill(rise.begin(), rise.end(), kNo);
        // The id of the vertex on the edge from corner c (bits) to corner d
        // of cube (i, j): d - c is a 0/1 vector, so the edge starts at c.
        auto edge_vertex = [&](int i, int j, int c, int d) {
            const int ci = i + (c & 1), cj = j + ((c >> 1) & 1), cz = (c >> 2) & 1;
            const int dir = d - c;  // bits of the step
            const std::size_t corner = static_cast<std::size_t>(cj) * nx + ci;
            std::uint32_t* slot;
            if (dir & 4) slot = &rise[4 * corner + ((dir & 3))];
            else slot = &(cz ? flat_hi : flat_lo)[3 * corner + ((dir & 3) - 1)];
            if (*slot == kNo) {
                const double ex = (dir & 1) * 0.5, ey = ((dir >> 1) & 1) * 0.5;
                const double zc = cz ? z[k + 1] : z[k];
                const double zz = (dir & 4) ? 0.5 * (z[k] + z[k + 1]) : zc;
                *slot = static_cast<std::uint32_t>(mesh.vertices.size());
                mesh.vertices.push_back({x0 + (ci + 0.5 + ex) * h, y0 + (cj + 0.5 + ey) * h, zz});
            }
            return *slot;
        };
        for (int j = 0; j + 1 < ny; ++j)
            for (int i = 0; i + 1 < nx; ++i) {
                int bits = 0;  // corner c inside?
                for (int c = 0; c < 8; ++c) {
                    const std::vector<std::uint8_t>& m = (c & 4) ? upper : lower;
                    bits |= m[static_cast<std::size_t>(j + ((c >> 1) & 1)) * nx + i + (c & 1)] << c;
                }
                if (bits == 0 || bits == 255) continue;
                for (const auto& p : kPerm) {
                    const int v[4] = {0, p[0], p[0] | p[1], 7};
                    int in[4], on = 0, off = 0, ins[4], outs[4];
                    for (int t = 0; t < 4; ++t) {
                        in[t] = (bits >> v[t]) & 1;
                        if (in[t]) ins[on++] = v[t];
                        else outs[off++] = v[t];
                    }
                    if (on == 0 || on == 4) continue;
                    auto cut = [&](int a, int b) { return a < b ? edge_vertex(i, j, a, b) : edge_vertex(i, j, b, a); };
                    // Outward normal: from the inside corners' mean to the outside ones'.
                    double dir[3] = {0, 0, 0};  // in mesh units (the layer gap scales z)
                    const double gap = z[k + 1] - z[k];
                    for (int t = 0; t < 4; ++t) {
                        const double w = in[t] ? -1.0 / on : 1.0 / off;
                        dir[0] += w * h * (v[t] & 1), dir[1] += w * h * ((v[t] >> 1) & 1);
                        dir[2] += w * gap * ((v[t] >> 2) & 1);
                    }
                    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                        const cmbg::Point3 &pa = mesh.vertices[a], &pb = mesh.vertices[b], &pc = mesh.vertices[c];
                        const double ux = pb.x - pa.x, uy = pb.y - pa.y, uz = pb.z - pa.z;
                        const double wx = pc.x - pa.x, wy = pc.y - pa.y, wz = pc.z - pa.z;
                        const double nxv = uy * wz - uz * wy, nyv = uz * wx - ux * wz, nzv = ux * wy - uy * wx;
                        if (nxv * dir[0] + nyv * dir[1] + nzv * dir[2] >= 0) mesh.triangles.push_back({a, b, c});
                        else mesh.triangles.push_back({a, c, b});
                    };
                    if (on == 1 || on == 3) {
                        const int apex = on == 1 ? ins[0] : outs[0];
                        const int* rest = on == 1 ? outs : ins;
                        emit(cut(apex, rest[0]), cut(apex, rest[1]), cut(apex, rest[2]));
                    } else {  // a quad: in0-out0, in0-out1, in1-out1, in1-out0
                        const std::uint32_t a = cut(ins[0], outs[0]), b = cut(ins[0], outs[1]);
                        const std::uint32_t c = cut(ins[1], outs[1]), d = cut(ins[1], outs[0]);
                        emit(a, b, c);
                        emit(a, c, d);
                    }
                }
            }
        lower.swap(upper);
        flat_lo.swap(flat_hi);
        std::fill(flat_hi.begin(), flat_hi.end(), kNo);
    }
    return out;
}

}  // namespace bench
