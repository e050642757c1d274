// compare.cpp — compare(): the driver (input checks, the reconstruction's
// sections at the mid-planes, per-plane comparisons, distances, B-Rep
// summaries), the report's invariant, and its text and JSON forms (see
// compare.hpp for the definitions).
#include "cmbg/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "compare_internal.hpp"
#include "json_writer.hpp"

namespace cmbg {
namespace {

/// Relative slack of the report checker's area comparison (areas are rounded sums).
constexpr double kAreaSlack = 1e-9;
/// Tolerance of the checker's recomputed mean IoU (a sum of rounded fractions).
constexpr double kMeanSlack = 1e-12;

/// An error for an empty mesh, a non-finite coordinate or an out-of-range index.
Error check_mesh(const TriangleMesh& m, const char* which) {
    const std::string w = which;
    if (m.vertices.empty() || m.triangles.empty())
        return make_error(ErrorCode::InvalidArgument, {}, w + " mesh is empty");
    for (std::size_t v = 0; v < m.vertices.size(); ++v) {
        const Point3& p = m.vertices[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            Location where;
            where.vertex = static_cast<int>(v);
            return make_error(ErrorCode::NonFinite, where, w + " mesh: coordinate not finite");
        }
    }
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        for (std::uint32_t v : m.triangles[t])
            if (v >= m.vertices.size())
                return make_error(ErrorCode::InvalidArgument, {},
                                  w + " mesh: triangle " + std::to_string(t) +
                                      " has an out-of-range vertex index");
    return {};
}

/// The B-Rep figures of one mesh.
SurfaceSummary summarize(const TriangleMesh& m, const CompareOptions& options) {
    CheckOptions co;
    co.self_intersections = options.self_intersections;
    const MeshReport rep = check(m, co);
    SurfaceSummary s;
    s.vertices = rep.vertices;
    s.triangles = rep.triangles;
    s.closed_manifold = rep.is_closed_manifold();
    s.oriented = rep.is_oriented();
    s.components = static_cast<std::uint32_t>(rep.components.size());
    for (const ComponentInfo& c : rep.components) {
        if (c.genus < 0 || s.genus < 0) s.genus = -1;
        else s.genus += c.genus;
    }
    s.volume = rep.volume;
    s.self_intersecting_pairs = rep.self_intersections.intersecting_pairs;
    s.valid_solid = rep.is_valid_solid();
    return s;
}

/// The reconstruction's sections at heights: all at once, or (when some
/// plane cannot be cut) plane by plane, with the error of each failed plane.
std::vector<Slice> recon_sections(const TriangleMesh& recon, const std::vector<double>& heights,
                                  SliceAxis axis, std::vector<std::string>& problems) {
    std::vector<Slice> out(heights.size());
    problems.assign(heights.size(), "");
    Result<Stack> all = slice_mesh_at(recon, heights, axis);
    if (all.ok()) {
        for (std::size_t k = 0; k < heights.size(); ++k) out[k] = std::move(all.value.slices[k]);
        return out;
    }
    for (std::size_t k = 0; k < heights.size(); ++k) {
        Result<Stack> one = slice_mesh_at(recon, {heights[k]}, axis);
        if (one.ok()) out[k] = std::move(one.value.slices[0]);
        else problems[k] = "reconstruction cannot be cut here: " + one.error.message;
        out[k].z = heights[k];
    }
    return out;
}

/// The diagonal of m's bounding box.
double diagonal(const TriangleMesh& m) {
    double lo[3] = {m.vertices[0].x, m.vertices[0].y, m.vertices[0].z};
    double hi[3] = {lo[0], lo[1], lo[2]};
    for (const Point3& p : m.vertices) {
        const double c[3] = {p.x, p.y, p.z};
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], c[a]);
            hi[a] = std::max(hi[a], c[a]);
        }
    }
    return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                     (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/// Everything but the truth sections, which the two entry points provide.
Result<ComparisonReport> run(const TriangleMesh& recon, const TriangleMesh& truth,
                             const std::vector<Slice>& truth_sections,
                             const CompareOptions& options) {
    Result<ComparisonReport> result;
    ComparisonReport& r = result.value;
    std::vector<double> heights;
    for (const Slice& s : truth_sections) heights.push_back(s.z);
    if (!heights.empty()) {
        std::vector<std::string> problems;
        const std::vector<Slice> rs = recon_sections(recon, heights, options.axis, problems);
        for (std::size_t k = 0; k < heights.size(); ++k) {
            PlaneComparison pc;
            if (problems[k].empty()) {
                pc = compare_sections(truth_sections[k], rs[k]);
            } else {
                pc.truth_contours = static_cast<std::uint32_t>(truth_sections[k].contours.size());
                pc.problem = problems[k];
            }
            pc.z = heights[k];
            r.planes.push_back(pc);
        }
    }
    double iou_sum = 0.0;
    r.min_iou = 1.0;
    for (const PlaneComparison& pc : r.planes) {
        r.topology_matches += pc.topology_match ? 1 : 0;
        iou_sum += pc.iou;
        r.min_iou = std::min(r.min_iou, pc.iou);
    }
    const double n = static_cast<double>(r.planes.size());
    r.topology_match_fraction = r.planes.empty() ? 1.0 : r.topology_matches / n;
    r.mean_iou = r.planes.empty() ? 1.0 : iou_sum / n;

    r.diagonal = diagonal(truth);
    const std::vector<Point3> rs = detail::sample_surface(recon, options.samples, options.seed);
    const std::vector<Point3> ts =
        detail::sample_surface(truth, options.samples, options.seed + 1);
    r.recon_samples = static_cast<std::uint32_t>(rs.size());
    r.truth_samples = static_cast<std::uint32_t>(ts.size());
    detail::TriangleGrid rg(recon), tg(truth);
    const detail::DirectedDistance rt = detail::directed_distance(rs, tg);
    const detail::DirectedDistance tr = detail::directed_distance(ts, rg);
    const double d = r.diagonal > 0 ? r.diagonal : 1.0;
    r.recon_to_truth_max = rt.max / d;
    r.truth_to_recon_max = tr.max / d;
    r.hausdorff = std::max(rt.max, tr.max) / d;
    r.mean_distance = 0.5 * (rt.mean + tr.mean) / d;

    r.recon = summarize(recon, options);
    r.truth = summarize(truth, options);
    r.volume_ratio = r.truth.volume != 0 ? r.recon.volume / r.truth.volume : 0.0;
    return result;
}

/// A number in %g form for the text report.
std::string num(double x) {
    constexpr int kDigits = 5;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", kDigits, x);
    return buf;
}

/// One surface's line of the text report.
std::string surface_text(const char* name, const SurfaceSummary& s) {
    return std::string(name) + ": " + std::to_string(s.triangles) + " triangles, " +
           (s.closed_manifold ? "closed manifold" : "NOT closed manifold") +
           (s.oriented ? ", oriented" : ", not oriented") + ", " +
           std::to_string(s.components) + " component(s), genus " + std::to_string(s.genus) +
           ", volume " + num(s.volume) + ", self-intersecting pairs " +
           std::to_string(s.self_intersecting_pairs) + "\n";
}

/// One surface as a JSON object.
void surface_json(detail::JsonWriter& j, const SurfaceSummary& s) {
    j.begin_object();
    j.field("vertices", s.vertices).field("triangles", s.triangles);
    j.field("closed_manifold", s.closed_manifold).field("oriented", s.oriented);
    j.field("components", s.components).field("genus", s.genus).field("volume", s.volume);
    j.field("self_intersecting_pairs", s.self_intersecting_pairs);
    j.field("valid_solid", s.valid_solid);
    j.end_object();
}

}  // namespace

Result<ComparisonReport> compare(const TriangleMesh& recon, const TriangleMesh& truth,
                                 const Stack& mid, const CompareOptions& options) {
    Result<ComparisonReport> result;
    result.error = check_mesh(recon, "reconstructed");
    if (result.error.ok()) result.error = check_mesh(truth, "truth");
    for (std::size_t k = 0; result.error.ok() && k < mid.slices.size(); ++k)
        if (!std::isfinite(mid.slices[k].z) || (k > 0 && !(mid.slices[k - 1].z < mid.slices[k].z))) {
            Location where;
            where.slice = static_cast<int>(k);
            result.error = make_error(ErrorCode::InvalidArgument, where,
                                      "mid-plane heights must be finite and strictly increasing");
        }
    if (!result.error.ok()) return result;
    return run(recon, truth, mid.slices, options);
}

Result<ComparisonReport> compare(const TriangleMesh& recon, const TriangleMesh& truth,
                                 const std::vector<double>& heights,
                                 const CompareOptions& options) {
    Result<ComparisonReport> result;
    result.error = check_mesh(recon, "reconstructed");
    if (result.error.ok()) result.error = check_mesh(truth, "truth");
    if (!result.error.ok()) return result;
    Stack truth_sections;
    if (!heights.empty()) {
        Result<Stack> t = slice_mesh_at(truth, heights, options.axis);
        if (!t.ok()) {
            result.error = t.error;
            result.error.message = "truth mesh: " + result.error.message;
            return result;
        }
        truth_sections = std::move(t.value);
    }
    return run(recon, truth, truth_sections.slices, options);
}

std::string check(const ComparisonReport& r) {
    std::uint32_t matches = 0;
    double sum = 0.0;
    for (std::size_t k = 0; k < r.planes.size(); ++k) {
        const PlaneComparison& p = r.planes[k];
        const std::string at = "plane " + std::to_string(k) + ": ";
        if (!(p.iou >= 0 && p.iou <= 1)) return at + "IoU outside [0, 1]";
        if (k > 0 && !(r.planes[k - 1].z < p.z)) return at + "z not increasing";
        if (p.topology_match && p.truth_contours != p.recon_contours)
            return at + "topology match with different contour counts";
        if (p.topology_match && !p.problem.empty()) return at + "topology match with a problem";
        if (p.intersection_area > std::min(p.truth_area, p.recon_area) * (1 + kAreaSlack))
            return at + "intersection larger than a region";
        matches += p.topology_match ? 1 : 0;
        sum += p.iou;
    }
    if (matches != r.topology_matches) return "topology match count disagrees with the planes";
    if (!r.planes.empty() &&
        std::fabs(sum / static_cast<double>(r.planes.size()) - r.mean_iou) > kMeanSlack)
        return "mean IoU disagrees with the planes";
    for (double x : {r.hausdorff, r.mean_distance, r.recon_to_truth_max, r.truth_to_recon_max})
        if (!(x >= 0) || !std::isfinite(x)) return "a distance is negative or not finite";
    if (r.mean_distance > r.hausdorff) return "mean distance above the Hausdorff distance";
    if (r.hausdorff != std::max(r.recon_to_truth_max, r.truth_to_recon_max))
        return "Hausdorff is not the larger directed maximum";
    return "";
}

std::string to_text(const ComparisonReport& r) {
    std::string s;
    for (std::size_t k = 0; k < r.planes.size(); ++k) {
        const PlaneComparison& p = r.planes[k];
        s += "plane " + std::to_string(k) + " z=" + num(p.z) + ": truth " +
             std::to_string(p.truth_contours) + " contour(s) depth " +
             std::to_string(p.truth_max_depth) + ", recon " + std::to_string(p.recon_contours) +
             " depth " + std::to_string(p.recon_max_depth) +
             (p.topology_match ? ", topology match" : ", topology DIFFERS") + ", IoU " +
             num(p.iou) + (p.problem.empty() ? "" : " (" + p.problem + ")") + "\n";
    }
    s += "mid-planes: " + std::to_string(r.topology_matches) + "/" +
         std::to_string(r.planes.size()) + " topology matches (" +
         num(100 * r.topology_match_fraction) + "%), mean IoU " + num(r.mean_iou) +
         ", min IoU " + num(r.min_iou) + "\n";
    s += "distances / diagonal " + num(r.diagonal) + ": Hausdorff " + num(r.hausdorff) +
         " (recon->truth " + num(r.recon_to_truth_max) + ", truth->recon " +
         num(r.truth_to_recon_max) + "), mean " + num(r.mean_distance) + "\n";
    s += "volume ratio " + num(r.volume_ratio) + "\n";
    s += surface_text("reconstruction", r.recon);
    s += surface_text("truth", r.truth);
    return s;
}

std::string to_json(const ComparisonReport& r) {
    detail::JsonWriter j;
    j.begin_object();
    j.key("planes").begin_array();
    for (const PlaneComparison& p : r.planes) {
        j.begin_object().field("z", p.z);
        j.field("truth_contours", p.truth_contours).field("recon_contours", p.recon_contours);
        j.field("truth_max_depth", p.truth_max_depth).field("recon_max_depth", p.recon_max_depth);
        j.field("topology_match", p.topology_match);
        j.field("truth_area", p.truth_area).field("recon_area", p.recon_area);
        j.field("intersection_area", p.intersection_area).field("iou", p.iou);
        j.field("problem", p.problem).end_object();
    }
    j.end_array();
    j.field("topology_matches", r.topology_matches);
    j.field("topology_match_fraction", r.topology_match_fraction);
    j.field("mean_iou", r.mean_iou).field("min_iou", r.min_iou);
    j.field("diagonal", r.diagonal).field("hausdorff", r.hausdorff);
    j.field("mean_distance", r.mean_distance);
    j.field("recon_to_truth_max", r.recon_to_truth_max);
    j.field("truth_to_recon_max", r.truth_to_recon_max);
    j.field("volume_ratio", r.volume_ratio);
    j.field("recon_samples", r.recon_samples).field("truth_samples", r.truth_samples);
    j.key("recon");
    surface_json(j, r.recon);
    j.key("truth");
    surface_json(j, r.truth);
    j.end_object();
    return j.take();
}

}  // namespace cmbg
