// dicom_stack.cpp — one RT-STRUCT ROI as a cmbg Stack (dicom.hpp): the
// CLOSED_PLANAR contours, checked to lie in axial planes, grouped into slices
// by plane offset, with the DICOM origin of every stacked contour.
//
// Steps (n contours, m points):
//   1. skip POINT / OPEN_* / unknown types and contours with a value problem
//      or fewer than 3 points, each with a warning;             O(n)
//   2. per contour: z range, mean z, Newell normal (about the centroid);  O(m)
//   3. planes = the least z of the "flat" contours (z spread ≤ kDicomSliceMergeMm),
//      sorted, merged within kDicomSliceMergeMm; spacing = the least gap;
//      no flat contour at all: the planes are oblique (parallel or not), an
//      error;                                                    O(n log n)
//   4. a contour whose z spread exceeds tol = max(kDicomSliceMergeMm,
//      kDicomPlanarityFraction · spacing) is either planar in a tilted plane
//      (its points lie within kDicomSliceMergeMm of its own Newell plane):
//      mixed planes, an error; or not planar: reported and skipped;
//   5. each remaining contour goes to the nearest plane within tol (else its
//      own mean z); contours of one slice in file order.      O(n log n)
// The tolerances decide how to read decimal-string input, not geometry: every
// combinatorial decision downstream is made by cmbg's exact predicates.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cmbg/dicom.hpp"

namespace cmbg {
namespace {

/// What step 2 measures of one contour.
struct Measured {
    int index = 0;  ///< in roi.contours
    double z_min = 0.0, z_max = 0.0, z_mean = 0.0;
    Point3 normal;  ///< Newell normal, unit length (0 when degenerate)
    Point3 centroid;
    double off_plane = 0.0;  ///< largest distance of a point from its own Newell plane
};

Measured measure(const DicomContour& c, int index) {
    Measured m;
    m.index = index;
    m.z_min = m.z_max = c.points[0].z;
    const double n = static_cast<double>(c.points.size());
    for (const Point3& p : c.points) {
        m.z_min = std::min(m.z_min, p.z);
        m.z_max = std::max(m.z_max, p.z);
        m.centroid.x += p.x;
        m.centroid.y += p.y;
        m.centroid.z += p.z;
    }
    m.centroid = {m.centroid.x / n, m.centroid.y / n, m.centroid.z / n};
    m.z_mean = m.centroid.z;
    Point3 sum;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
        const Point3& a = c.points[i];
        const Point3& b = c.points[(i + 1) % c.points.size()];
        const double ax = a.x - m.centroid.x, ay = a.y - m.centroid.y, az = a.z - m.centroid.z;
        const double bx = b.x - m.centroid.x, by = b.y - m.centroid.y, bz = b.z - m.centroid.z;
        sum.x += (ay - by) * (az + bz);
        sum.y += (az - bz) * (ax + bx);
        sum.z += (ax - bx) * (ay + by);
    }
    const double len = std::sqrt(sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
    if (len > 0.0 && std::isfinite(len)) m.normal = {sum.x / len, sum.y / len, sum.z / len};
    for (const Point3& p : c.points) {
        const double d = (p.x - m.centroid.x) * m.normal.x + (p.y - m.centroid.y) * m.normal.y +
                         (p.z - m.centroid.z) * m.normal.z;
        m.off_plane = std::max(m.off_plane, std::fabs(d));
    }
    return m;
}

/// Sine of the angle between two unit vectors (|a × b|).
double sine(const Point3& a, const Point3& b) {
    const double x = a.y * b.z - a.z * b.y, y = a.z * b.x - a.x * b.z, z = a.x * b.y - a.y * b.x;
    return std::sqrt(x * x + y * y + z * z);
}

std::string fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string normal_text(const Point3& n) {
    return "(" + fmt(n.x) + ", " + fmt(n.y) + ", " + fmt(n.z) + ")";
}

std::string roi_label(const DicomRoi& roi) {
    return "ROI " + std::to_string(roi.number) + " '" + roi.name + "'";
}

}  // namespace

Result<RoiStack> roi_to_stack(const RtStruct& rt, int r) {
    Result<RoiStack> out;
    RoiStack& rs = out.value;
    rs.stack.file = rt.file;
    Location where;
    where.file = rt.file;
    if (r < 0 || static_cast<std::size_t>(r) >= rt.rois.size()) {
        out.error = make_error(ErrorCode::InvalidArgument, where, "no ROI at index " + std::to_string(r));
        return out;
    }
    const DicomRoi& roi = rt.rois[static_cast<std::size_t>(r)];
    const std::string label = roi_label(roi);
    auto item = [&](int i) {
        return label + ", contour item " + std::to_string(roi.contours[static_cast<std::size_t>(i)].item);
    };

    // 1–2. usable closed contours, measured.
    std::vector<Measured> used;
    for (std::size_t i = 0; i < roi.contours.size(); ++i) {
        const DicomContour& c = roi.contours[i];
        const int ii = static_cast<int>(i);
        switch (c.geometry) {
            case ContourGeometry::ClosedPlanar: ++rs.closed; break;
            case ContourGeometry::Point: ++rs.point; break;
            case ContourGeometry::OpenPlanar:
            case ContourGeometry::OpenNonplanar: ++rs.open; break;
            case ContourGeometry::Other: ++rs.other; break;
        }
        if (c.geometry != ContourGeometry::ClosedPlanar) {
            rs.warnings.push_back(item(ii) + ": " + (c.geometry_name.empty() ? "no" : c.geometry_name) +
                                  " geometric type, skipped (only CLOSED_PLANAR contours bound a solid)");
            continue;
        }
        if (!c.problem.ok() || c.points.size() < 3) {
            ++rs.defective;
            rs.warnings.push_back(item(ii) + ": skipped: " +
                                  (c.problem.ok() ? std::to_string(c.points.size()) + " points (a closed contour needs 3)"
                                                  : c.problem.to_string()));
            continue;
        }
        used.push_back(measure(c, ii));
    }
    if (used.empty()) {
        out.error = make_error(ErrorCode::Unsupported, where,
                               label + " has no usable CLOSED_PLANAR contour (" +
                                   std::to_string(roi.contours.size()) + " contours in all)");
        return out;
    }

    // 3. the axial planes of the flat contours.
    std::vector<double> planes;
    for (const Measured& m : used)
        if (m.z_max - m.z_min <= kDicomSliceMergeMm) planes.push_back(m.z_min);  // a value of the file
    if (planes.empty()) {
        const Measured& first = used.front();
        for (const Measured& m : used)
            if (sine(m.normal, first.normal) > kDicomAxialSine) {
                out.error = make_error(ErrorCode::InvalidArgument, where,
                                       label + ": contours in planes that are not parallel: " + item(first.index) +
                                           " has normal " + normal_text(first.normal) + ", " + item(m.index) +
                                           " has " + normal_text(m.normal));
                return out;
            }
        out.error = make_error(ErrorCode::Unsupported, where,
                               label + ": the contours lie in oblique parallel planes (normal " +
                                   normal_text(first.normal) +
                                   "); only axial planes (normal +-z) are supported");
        return out;
    }
    std::sort(planes.begin(), planes.end());
    std::vector<double> merged;
    for (double z : planes)
        if (merged.empty() || z - merged.back() > kDicomSliceMergeMm) merged.push_back(z);
    double spacing = 0.0;
    for (std::size_t i = 1; i < merged.size(); ++i) {
        const double gap = merged[i] - merged[i - 1];
        if (spacing == 0.0 || gap < spacing) spacing = gap;
    }
    const double tol = std::max(kDicomSliceMergeMm, kDicomPlanarityFraction * spacing);

    // 4–5. planarity and slice assignment.
    struct Placed {
        double key;
        int index;
    };
    std::vector<Placed> placed;
    for (const Measured& m : used) {
        const double spread = m.z_max - m.z_min;
        if (spread > tol) {
            if (m.off_plane <= kDicomSliceMergeMm) {
                out.error = make_error(ErrorCode::InvalidArgument, where,
                                       label + ": mixed planes: " + item(m.index) + " is planar with normal " +
                                           normal_text(m.normal) + ", not parallel to the axial slices");
                return out;
            }
            ++rs.nonplanar;
            rs.warnings.push_back(item(m.index) + ": not planar: its points span z from " + fmt(m.z_min) +
                                  " to " + fmt(m.z_max) + " mm (tolerance " + fmt(tol) + " mm), skipped");
            continue;
        }
        const auto it = std::lower_bound(merged.begin(), merged.end(), m.z_mean);
        double key = m.z_mean, best = tol;
        if (it != merged.end() && *it - m.z_mean <= best) {
            key = *it;
            best = *it - m.z_mean;
        }
        if (it != merged.begin() && m.z_mean - *(it - 1) <= best) key = *(it - 1);
        placed.push_back({key, m.index});
    }
    if (placed.empty()) {
        out.error = make_error(ErrorCode::Unsupported, where, label + ": no planar CLOSED_PLANAR contour left");
        return out;
    }
    std::stable_sort(placed.begin(), placed.end(),
                     [](const Placed& a, const Placed& b) { return a.key < b.key; });
    for (const Placed& p : placed) {
        if (rs.stack.slices.empty() || p.key - rs.stack.slices.back().z > kDicomSliceMergeMm) {
            Slice s;
            s.z = p.key;
            rs.stack.slices.push_back(std::move(s));
            rs.origins.emplace_back();
        }
        const DicomContour& c = roi.contours[static_cast<std::size_t>(p.index)];
        Contour k;
        k.points.reserve(c.points.size());
        for (const Point3& q : c.points) k.points.push_back({q.x, q.y});
        rs.stack.slices.back().contours.push_back(std::move(k));
        rs.origins.back().push_back({roi.number, c.item, c.offset});
    }
    rs.z_min = rs.stack.slices.front().z;
    rs.z_max = rs.stack.slices.back().z;
    for (std::size_t i = 1; i < rs.stack.slices.size(); ++i) {
        const double gap = rs.stack.slices[i].z - rs.stack.slices[i - 1].z;
        if (rs.min_spacing == 0.0 || gap < rs.min_spacing) rs.min_spacing = gap;
    }
    return out;
}

std::string describe_origin(const RtStruct& rt, const RoiStack& rs, const Location& where) {
    if (where.slice < 0 || static_cast<std::size_t>(where.slice) >= rs.origins.size()) return "";
    const std::vector<DicomOrigin>& slice = rs.origins[static_cast<std::size_t>(where.slice)];
    const double z = rs.stack.slices[static_cast<std::size_t>(where.slice)].z;
    if (where.contour < 0 || static_cast<std::size_t>(where.contour) >= slice.size())
        return "slice at z = " + fmt(z) + " mm";
    const DicomOrigin& o = slice[static_cast<std::size_t>(where.contour)];
    std::string name;
    for (const DicomRoi& roi : rt.rois)
        if (roi.number == o.roi_number) name = " '" + roi.name + "'";
    return "ROI " + std::to_string(o.roi_number) + name + ", contour item " + std::to_string(o.contour_item) +
           " (byte " + std::to_string(o.offset) + "), z = " + fmt(z) + " mm";
}

Error annotate(Error error, const RtStruct& rt, const RoiStack& rs) {
    if (error.ok()) return error;
    const std::string origin = describe_origin(rt, rs, error.where);
    if (!origin.empty()) error.message += " [DICOM " + origin + "]";
    return error;
}

std::string roi_file_stem(const DicomRoi& roi) {
    std::string stem = std::to_string(roi.number) + "_";
    for (char ch : roi.name) {
        const bool keep = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                          ch == '-' || ch == '_';
        stem += keep ? ch : '_';
    }
    if (roi.name.empty()) stem += "roi";
    return stem;
}

}  // namespace cmbg
