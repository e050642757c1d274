// dicom.hpp — DICOM RT Structure Set (RT-STRUCT) input, read by a minimal
// hand-written DICOM Part 10 reader (no DICOM library), and the conversion of
// one ROI (region of interest: an organ, a target volume) into a Stack.
//
// Reader (src/dicom_parse.cpp, the byte level; src/dicom_rtstruct.cpp, the model):
//   * 128-byte preamble + "DICM", then the file meta group (0002,xxxx), always
//     explicit VR little endian; the transfer syntax (0002,0010) chooses the
//     data set's encoding: explicit VR LE (1.2.840.10008.1.2.1) or implicit
//     VR LE (1.2.840.10008.1.2). Big endian, deflated and compressed syntaxes
//     are rejected (Unsupported). A file without the preamble whose first
//     element is of group 0002 or 0008 (a "raw" data set, as some toolkits
//     write; pydicom's own rtstruct.dcm test file is one) is read too, with the
//     VR mode guessed from its first element; anything else without "DICM" is
//     rejected.
//   * Sequences and items of defined or undefined length, nested to
//     kDicomMaxDepth with an explicit stack (iterative). Every declared length
//     is checked against the bytes that remain in the enclosing container
//     before anything is read or allocated; odd lengths are errors.
//   * Implicit VR: the only VRs that matter are SQ; the three sequences cmbg
//     descends into are known, an unknown tag of undefined length is parsed
//     as a sequence, any other element is skipped by its length.
//   * Extracted: Structure Set ROI Sequence (3006,0020) → ROI Number
//     (3006,0022), ROI Name (3006,0026); ROI Contour Sequence (3006,0039) →
//     Referenced ROI Number (3006,0084), Contour Sequence (3006,0040) →
//     Contour Geometric Type (3006,0042), Number of Contour Points (3006,0046),
//     Contour Data (3006,0050, decimal strings x\y\z\...). Everything else is
//     skipped.
//   Structural errors (truncation, bad lengths, nesting) make the file
//   unreadable: an Error naming the file, the byte offset and the tag. A
//   problem inside one contour item (an unparsable number, a point count that
//   differs from Number of Contour Points) is kept with that contour
//   (DicomContour::problem) so the other ROIs stay usable; rois/conversion
//   report it.
//
// Conversion (src/dicom_stack.cpp): CLOSED_PLANAR contours only (POINT,
// OPEN_PLANAR, OPEN_NONPLANAR are reported and skipped). The plane of each
// contour comes from its Newell normal; cmbg handles axial planes (normal
// ±z), the frame of nearly every RT-STRUCT: slices are z in patient mm and
// x, y are kept, so the mesh overlays the image in other tools. Oblique
// planes (all parallel but not ±z) are rejected with a clear error rather
// than rotated (a rotation would move the mesh off the patient frame by
// rounding; not done in this version). Tolerances are named below.
//
// Complexity: reading is O(file size); conversion O(n log n) in the contours
// (sorting by plane offset) plus O(points).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cmbg/contour.hpp"
#include "cmbg/geometry.hpp"
#include "cmbg/status.hpp"

namespace cmbg {

/// Deepest nesting of sequences the reader follows; deeper is LimitExceeded
/// (RT-STRUCT needs 3; real files stay under 10).
inline constexpr int kDicomMaxDepth = 64;

/// Offset of the "DICM" magic (after the 128-byte preamble).
inline constexpr std::size_t kDicomPreambleSize = 128;

/// Contour Geometric Type (3006,0042).
enum class ContourGeometry : std::uint8_t { ClosedPlanar, OpenPlanar, OpenNonplanar, Point, Other };

/// One item of a Contour Sequence (3006,0040).
struct DicomContour {
    ContourGeometry geometry = ContourGeometry::Other;
    std::string geometry_name;     ///< the value as written ("CLOSED_PLANAR", ...)
    long declared_points = -1;     ///< Number of Contour Points; -1 if absent
    std::vector<Point3> points;    ///< Contour Data, patient frame mm
    int item = 0;                  ///< 0-based index in its Contour Sequence
    std::size_t offset = 0;        ///< byte offset of the item tag in the file
    Error problem;                 ///< a defect of this contour's values (skipped when set)
};

/// One ROI: its Structure Set ROI Sequence entry joined with its ROI
/// Contour Sequence item (by ROI Number).
struct DicomRoi {
    long number = -1;              ///< ROI Number (3006,0022)
    std::string name;              ///< ROI Name (3006,0026), trailing spaces removed
    std::vector<DicomContour> contours;
    int contour_item = -1;         ///< index in the ROI Contour Sequence; -1: no contours
};

struct RtStruct {
    std::string file;
    std::string transfer_syntax;   ///< UID, padding removed
    std::vector<DicomRoi> rois;    ///< in Structure Set ROI Sequence order
    std::vector<std::string> warnings;  ///< e.g. contours referencing no declared ROI
};

/// Whether the bytes begin with a DICOM Part 10 preamble and "DICM".
[[nodiscard]] bool is_dicom_part10(std::string_view bytes);

/// Parses an RT Structure Set. file is used in messages only.
[[nodiscard]] Result<RtStruct> read_rtstruct(std::string_view bytes, const std::string& file = "");

/// Reads an RT Structure Set file from disk.
[[nodiscard]] Result<RtStruct> read_rtstruct_file(const std::string& path);

/// The ROI whose number (all digits) or else name equals selector; -1 if none.
[[nodiscard]] int find_roi(const RtStruct& rt, const std::string& selector);

/// The model's invariants: "" when every ROI has a unique non-negative
/// number, its contours are in file order, every contour without a problem
/// has finite points matching its declared count, and a contour with a
/// syntax problem holds no points; otherwise the first violation.
[[nodiscard]] std::string check(const RtStruct& rt);

/// "CLOSED_PLANAR" etc.
[[nodiscard]] const char* geometry_name(ContourGeometry g);

// ---- conversion -------------------------------------------------------------

/// Contours whose plane offsets (z) differ by at most this many mm are one
/// slice: DS strings of one plane written by different code paths may differ
/// in the last printed digits (DS holds at most 16 characters).
inline constexpr double kDicomSliceMergeMm = 1e-3;

/// A CLOSED_PLANAR contour whose z values spread over more than this fraction
/// of the ROI's minimum slice spacing (and more than kDicomSliceMergeMm) is
/// not planar: reported and skipped.
inline constexpr double kDicomPlanarityFraction = 0.1;

/// Largest sine of the angle between a contour's Newell normal and the z axis
/// for an axial contour (about 0.06 degrees); beyond, the plane is oblique.
inline constexpr double kDicomAxialSine = 1e-3;

/// Where a contour of the converted stack came from.
struct DicomOrigin {
    long roi_number = -1;
    int contour_item = -1;         ///< index in the ROI's Contour Sequence
    std::size_t offset = 0;        ///< byte offset of that item
};

struct RoiStack {
    Stack stack;                   ///< slices by increasing z (mm), x and y as in the file
    /// origins[s][c]: the DICOM contour of stack.slices[s].contours[c].
    std::vector<std::vector<DicomOrigin>> origins;
    std::vector<std::string> warnings;  ///< skipped contours, with the reason
    std::size_t closed = 0, open = 0, point = 0, other = 0, nonplanar = 0, defective = 0;
    double z_min = 0.0, z_max = 0.0;   ///< of the stacked contours
    double min_spacing = 0.0;      ///< smallest gap between slices (0 for one slice)
};

/// The CLOSED_PLANAR contours of rt.rois[roi] as a stack of axial slices.
/// Errors: Unsupported for oblique planes or no usable closed contour,
/// InvalidArgument for planes that are not mutually parallel.
[[nodiscard]] Result<RoiStack> roi_to_stack(const RtStruct& rt, int roi);

/// The DICOM contour behind a stack location: "ROI 3 'Bladder', contour
/// item 12 (byte 4242)", or "" when the location names no contour.
[[nodiscard]] std::string describe_origin(const RtStruct& rt, const RoiStack& rs,
                                          const Location& where);

/// The error with its DICOM contour appended to the message (when known).
[[nodiscard]] Error annotate(Error error, const RtStruct& rt, const RoiStack& rs);

/// "NN_name" from a ROI: letters, digits, '-', '_' kept, others '_', for file names.
[[nodiscard]] std::string roi_file_stem(const DicomRoi& roi);

}  // namespace cmbg
