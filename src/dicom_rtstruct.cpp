// dicom_rtstruct.cpp — the RT-STRUCT model from the parser's events
// (dicom.hpp; DICOM PS3.3 C.8.8.5 Structure Set module, C.8.8.6 ROI Contour
// module): ROI numbers and names from the Structure Set ROI Sequence, joined
// by ROI Number with the contours of the ROI Contour Sequence.
//
// The consumer keeps its own path of open sequences; an attribute counts only
// at its place in the module:
//
//   (3006,0020)[i] / (3006,0022) ROI Number, (3006,0026) ROI Name
//   (3006,0039)[i] / (3006,0084) Referenced ROI Number
//   (3006,0039)[i] / (3006,0040)[j] / (3006,0042) type, (3006,0046) count, (3006,0050) data
//
// Value parsing is strict: IS and DS values are decimal strings with optional
// surrounding spaces (PS3.5 §6.2), multiple values separated by '\'.
#include <charconv>
#include <cmath>
#include <map>

#include "cmbg/dicom.hpp"
#include "cmbg/io.hpp"
#include "dicom_internal.hpp"

namespace cmbg {
namespace {

using detail::DicomEvent;

/// A value without its padding (spaces, NUL) on either side.
std::string_view trim(std::string_view v) {
    while (!v.empty() && (v.back() == ' ' || v.back() == '\0')) v.remove_suffix(1);
    while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
    return v;
}

/// One IS value (an integer string); false if it is not exactly one integer.
bool parse_is(std::string_view v, long& out) {
    v = trim(v);
    if (!v.empty() && v.front() == '+') v.remove_prefix(1);
    if (v.empty()) return false;
    const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    return ec == std::errc() && p == v.data() + v.size();
}

/// One DS value (a decimal string); false if not a finite number.
bool parse_ds(std::string_view v, double& out) {
    v = trim(v);
    if (!v.empty() && v.front() == '+') v.remove_prefix(1);
    if (v.empty()) return false;
    const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    return ec == std::errc() && p == v.data() + v.size() && std::isfinite(out);
}

ContourGeometry geometry_of(std::string_view v) {
    v = trim(v);
    if (v == "CLOSED_PLANAR") return ContourGeometry::ClosedPlanar;
    if (v == "OPEN_PLANAR") return ContourGeometry::OpenPlanar;
    if (v == "OPEN_NONPLANAR") return ContourGeometry::OpenNonplanar;
    if (v == "POINT") return ContourGeometry::Point;
    return ContourGeometry::Other;
}

/// A contour item as read, values parsed at the item's end.
struct PendingContour {
    DicomContour contour;
    std::string_view count, data;
    std::size_t count_offset = 0, data_offset = 0;
};

/// The event consumer: a path of open sequences and the items being filled.
class Builder {
public:
    Builder(const std::string& file, RtStruct& out) : file_(file), out_(out) {}

    Error consume(const std::vector<DicomEvent>& events) {
        for (const DicomEvent& ev : events) {
            Error e;
            switch (ev.kind) {
                case DicomEvent::Kind::SequenceBegin: path_.push_back({ev.tag, -1, ev.offset}); break;
                case DicomEvent::Kind::SequenceEnd: path_.pop_back(); break;
                case DicomEvent::Kind::ItemBegin: e = item_begin(ev); break;
                case DicomEvent::Kind::ItemEnd: e = item_end(ev); break;
                case DicomEvent::Kind::Element: e = element(ev); break;
            }
            if (!e.ok()) return e;
        }
        return join();
    }

private:
    struct Open {
        std::uint32_t tag;
        int item;
        std::size_t offset;
    };

    bool at(std::uint32_t outer) const { return path_.size() == 1 && path_[0].tag == outer; }
    bool at(std::uint32_t outer, std::uint32_t inner) const {
        return path_.size() == 2 && path_[0].tag == outer && path_[1].tag == inner;
    }

    Error item_begin(const DicomEvent& ev) {
        path_.back().item = ev.item;
        path_.back().offset = ev.offset;
        if (at(detail::kTagStructureSetRoiSequence)) {
            roi_ = DicomRoi{};
            roi_offset_ = ev.offset;
        } else if (at(detail::kTagRoiContourSequence)) {
            ref_ = -1;
            contours_.clear();
        } else if (at(detail::kTagRoiContourSequence, detail::kTagContourSequence)) {
            pending_ = PendingContour{};
            pending_.contour.item = ev.item;
            pending_.contour.offset = ev.offset;
        }
        return Error{};
    }

    Error item_end(const DicomEvent& ev) {
        if (at(detail::kTagStructureSetRoiSequence)) {
            if (roi_.number < 0)
                return detail::dicom_error(ErrorCode::Syntax, file_, roi_offset_, detail::kTagRoiNumber,
                                           "Structure Set ROI item " + std::to_string(ev.item) +
                                               " has no valid ROI Number");
            if (declared_.count(roi_.number))
                return detail::dicom_error(ErrorCode::Syntax, file_, roi_offset_, detail::kTagRoiNumber,
                                           "ROI Number " + std::to_string(roi_.number) + " declared twice");
            declared_[roi_.number] = out_.rois.size();
            out_.rois.push_back(roi_);
        } else if (at(detail::kTagRoiContourSequence)) {
            if (ref_ < 0) {
                out_.warnings.push_back("ROI Contour item " + std::to_string(ev.item) +
                                        " has no Referenced ROI Number: its " +
                                        std::to_string(contours_.size()) + " contours are ignored");
            } else {
                Refs& r = refs_[ref_];
                r.item = ev.item;
                ++r.items;
                for (DicomContour& c : contours_) r.contours.push_back(std::move(c));
            }
        } else if (at(detail::kTagRoiContourSequence, detail::kTagContourSequence)) {
            finish_contour();
            contours_.push_back(std::move(pending_.contour));
        }
        return Error{};
    }

    Error element(const DicomEvent& ev) {
        if (at(detail::kTagStructureSetRoiSequence)) {
            if (ev.tag == detail::kTagRoiNumber && (!parse_is(ev.value, roi_.number) || roi_.number < 0))
                return detail::dicom_error(ErrorCode::Syntax, file_, ev.offset, ev.tag,
                                           "ROI Number '" + std::string(trim(ev.value).substr(0, 40)) +
                                               "' is not a non-negative integer");
            if (ev.tag == detail::kTagRoiName) roi_.name = std::string(trim(ev.value));
        } else if (at(detail::kTagRoiContourSequence)) {
            if (ev.tag == detail::kTagReferencedRoiNumber && !parse_is(ev.value, ref_))
                return detail::dicom_error(ErrorCode::Syntax, file_, ev.offset, ev.tag,
                                           "Referenced ROI Number '" +
                                               std::string(trim(ev.value).substr(0, 40)) +
                                               "' is not an integer");
        } else if (at(detail::kTagRoiContourSequence, detail::kTagContourSequence)) {
            DicomContour& c = pending_.contour;
            if (ev.tag == detail::kTagContourGeometricType) {
                c.geometry = geometry_of(ev.value);
                c.geometry_name = std::string(trim(ev.value));
            } else if (ev.tag == detail::kTagNumberOfContourPoints) {
                pending_.count = ev.value;
                pending_.count_offset = ev.offset;
            } else if (ev.tag == detail::kTagContourData) {
                pending_.data = ev.value;
                pending_.data_offset = ev.offset;
            }
        }
        return Error{};
    }

    /// Parses the pending contour's count and data; a defect becomes its problem.
    void finish_contour() {
        DicomContour& c = pending_.contour;
        const std::string where = "ROI Contour item " + std::to_string(path_[0].item) + ", contour item " +
                                  std::to_string(c.item) + ": ";
        if (!pending_.count.empty() && !parse_is(pending_.count, c.declared_points)) {
            c.problem = detail::dicom_error(ErrorCode::Syntax, file_, pending_.count_offset,
                                            detail::kTagNumberOfContourPoints,
                                            where + "Number of Contour Points is not an integer");
            return;
        }
        std::string_view rest = pending_.data;
        std::size_t values = 0;
        Point3 p;
        while (!trim(rest).empty()) {
            const std::size_t cut = rest.find('\\');
            const std::string_view token = rest.substr(0, cut);
            double v = 0.0;
            if (!parse_ds(token, v)) {
                c.problem = detail::dicom_error(ErrorCode::Syntax, file_, pending_.data_offset,
                                                detail::kTagContourData,
                                                where + "value " + std::to_string(values) + " '" +
                                                    std::string(trim(token).substr(0, 40)) +
                                                    "' is not a finite decimal number");
                c.points.clear();
                return;
            }
            (values % 3 == 0 ? p.x : values % 3 == 1 ? p.y : p.z) = v;
            if (values % 3 == 2) c.points.push_back(p);
            ++values;
            if (cut == std::string_view::npos) break;
            rest.remove_prefix(cut + 1);
            if (trim(rest).empty()) {  // a trailing '\' leaves an empty value
                c.problem = detail::dicom_error(ErrorCode::Syntax, file_, pending_.data_offset,
                                                detail::kTagContourData, where + "empty value after the last '\\'");
                c.points.clear();
                return;
            }
        }
        if (values % 3 != 0) {
            c.problem = detail::dicom_error(ErrorCode::CountMismatch, file_, pending_.data_offset,
                                            detail::kTagContourData,
                                            where + std::to_string(values) +
                                                " values are not a whole number of (x, y, z) points");
            c.points.clear();
            return;
        }
        if (c.declared_points >= 0 && static_cast<std::size_t>(c.declared_points) != c.points.size())
            c.problem = detail::dicom_error(ErrorCode::CountMismatch, file_, pending_.count_offset,
                                            detail::kTagNumberOfContourPoints,
                                            where + "Number of Contour Points is " +
                                                std::to_string(c.declared_points) + " but Contour Data holds " +
                                                std::to_string(c.points.size()) + " points");
    }

    /// Attaches the contours to the declared ROIs (by ROI Number).
    Error join() {
        for (auto& [number, refs] : refs_) {  // std::map: ascending ROI Number, deterministic
            const auto it = declared_.find(number);
            if (it == declared_.end()) {
                out_.warnings.push_back("ROI Contour item " + std::to_string(refs.item) +
                                        " references ROI Number " + std::to_string(number) +
                                        ", which the Structure Set ROI Sequence does not declare: " +
                                        std::to_string(refs.contours.size()) + " contours ignored");
                continue;
            }
            DicomRoi& roi = out_.rois[it->second];
            roi.contour_item = refs.item;
            if (refs.items > 1)
                out_.warnings.push_back("ROI " + std::to_string(number) + " has " +
                                        std::to_string(refs.items) + " ROI Contour items; their contours are merged");
            roi.contours = std::move(refs.contours);
        }
        return Error{};
    }

    struct Refs {
        int item = -1;   ///< the (last) ROI Contour item
        int items = 0;
        std::vector<DicomContour> contours;
    };

    const std::string& file_;
    RtStruct& out_;
    std::vector<Open> path_;
    DicomRoi roi_;
    std::size_t roi_offset_ = 0;
    long ref_ = -1;
    std::vector<DicomContour> contours_;
    PendingContour pending_;
    std::map<long, std::size_t> declared_;  ///< ROI Number -> index in out_.rois
    std::map<long, Refs> refs_;             ///< Referenced ROI Number -> contours
};

}  // namespace

bool is_dicom_part10(std::string_view bytes) {
    return bytes.size() >= kDicomPreambleSize + 4 && bytes.substr(kDicomPreambleSize, 4) == "DICM";
}

Result<RtStruct> read_rtstruct(std::string_view bytes, const std::string& file) {
    Result<RtStruct> out;
    out.value.file = file;
    detail::DicomParse parse;
    out.error = detail::parse_dicom(bytes, file, parse);
    if (!out.ok()) return out;
    out.value.transfer_syntax = parse.transfer_syntax;
    Builder builder(file, out.value);
    out.error = builder.consume(parse.events);
    return out;
}

Result<RtStruct> read_rtstruct_file(const std::string& path) {
    std::string bytes;
    Result<RtStruct> out;
    out.error = read_file(path, bytes);
    if (!out.ok()) return out;
    return read_rtstruct(bytes, path);
}

int find_roi(const RtStruct& rt, const std::string& selector) {
    long number = -1;
    const bool numeric = !selector.empty() && selector.find_first_not_of("0123456789") == std::string::npos &&
                         parse_is(selector, number);
    for (std::size_t i = 0; i < rt.rois.size(); ++i)
        if (numeric && rt.rois[i].number == number) return static_cast<int>(i);
    for (std::size_t i = 0; i < rt.rois.size(); ++i)
        if (rt.rois[i].name == selector) return static_cast<int>(i);
    return -1;
}

const char* geometry_name(ContourGeometry g) {
    switch (g) {
        case ContourGeometry::ClosedPlanar: return "CLOSED_PLANAR";
        case ContourGeometry::OpenPlanar: return "OPEN_PLANAR";
        case ContourGeometry::OpenNonplanar: return "OPEN_NONPLANAR";
        case ContourGeometry::Point: return "POINT";
        case ContourGeometry::Other: return "other";
    }
    return "other";
}

std::string check(const RtStruct& rt) {
    std::map<long, int> seen;
    for (std::size_t r = 0; r < rt.rois.size(); ++r) {
        const DicomRoi& roi = rt.rois[r];
        if (roi.number < 0) return "ROI " + std::to_string(r) + " has no number";
        if (!seen.emplace(roi.number, 0).second) return "ROI Number " + std::to_string(roi.number) + " twice";
        for (std::size_t c = 0; c < roi.contours.size(); ++c) {
            const DicomContour& k = roi.contours[c];
            if (c > 0 && k.offset <= roi.contours[c - 1].offset)
                return "ROI " + std::to_string(roi.number) + ": contours out of file order at " + std::to_string(c);
            if (!k.problem.ok()) {
                if (!k.points.empty() && k.problem.code != ErrorCode::CountMismatch)
                    return "ROI " + std::to_string(roi.number) + " contour " + std::to_string(c) +
                           ": points kept despite a syntax problem";
                continue;
            }
            if (k.declared_points >= 0 && static_cast<std::size_t>(k.declared_points) != k.points.size())
                return "ROI " + std::to_string(roi.number) + " contour " + std::to_string(c) +
                       ": point count differs from the declared count without a problem";
            for (const Point3& p : k.points)
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                    return "ROI " + std::to_string(roi.number) + " contour " + std::to_string(c) +
                           ": a non-finite coordinate";
        }
    }
    return "";
}

}  // namespace cmbg
