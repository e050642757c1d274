// dicom_internal.hpp — the byte-level DICOM element parser shared by
// dicom_parse.cpp (which implements it) and dicom_rtstruct.cpp (which turns
// its events into the RT-STRUCT model). Not installed.
//
// The parser flattens the data set into events in file order:
//
//   SequenceBegin(tag)  ItemBegin(k)  Element(tag, value)...  ItemEnd  ...  SequenceEnd
//
// Only elements of group 3006 (the RT-STRUCT module) are reported as
// Element events (their value bytes as a view into the file); everything
// else is skipped by its length. Sequence and item events are reported for
// every sequence, so that the consumer knows the nesting path of an element.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cmbg/status.hpp"

namespace cmbg::detail {

inline constexpr std::uint32_t kTagItem = 0xFFFEE000u;           ///< item
inline constexpr std::uint32_t kTagItemDelimiter = 0xFFFEE00Du;  ///< end of an undefined-length item
inline constexpr std::uint32_t kTagSequenceDelimiter = 0xFFFEE0DDu;  ///< end of an undefined-length sequence
inline constexpr std::uint32_t kTagTransferSyntax = 0x00020010u;
inline constexpr std::uint32_t kUndefinedLength = 0xFFFFFFFFu;
inline constexpr std::uint16_t kGroupMeta = 0x0002;
inline constexpr std::uint16_t kGroupRtStruct = 0x3006;
/// A file without preamble is read as a raw data set when its first element
/// is of this group (Identifying, always present) or of the meta group.
inline constexpr std::uint16_t kRawDataSetGroup = 0x0008;

// The sequences and attributes cmbg reads (DICOM PS3.3 C.8.8.5 / C.8.8.6).
inline constexpr std::uint32_t kTagStructureSetRoiSequence = 0x30060020u;
inline constexpr std::uint32_t kTagRoiNumber = 0x30060022u;
inline constexpr std::uint32_t kTagRoiName = 0x30060026u;
inline constexpr std::uint32_t kTagRoiContourSequence = 0x30060039u;
inline constexpr std::uint32_t kTagContourSequence = 0x30060040u;
inline constexpr std::uint32_t kTagContourGeometricType = 0x30060042u;
inline constexpr std::uint32_t kTagNumberOfContourPoints = 0x30060046u;
inline constexpr std::uint32_t kTagContourData = 0x30060050u;
inline constexpr std::uint32_t kTagReferencedRoiNumber = 0x30060084u;

struct DicomEvent {
    enum class Kind : std::uint8_t { Element, SequenceBegin, SequenceEnd, ItemBegin, ItemEnd };
    Kind kind = Kind::Element;
    std::uint32_t tag = 0;     ///< element or sequence tag (items: the sequence's)
    std::size_t offset = 0;    ///< byte offset of the element / item tag
    std::string_view value;    ///< Element only: the value bytes
    int item = -1;             ///< ItemBegin / ItemEnd: 0-based index in its sequence
};

struct DicomParse {
    std::string transfer_syntax;  ///< "" for a raw data set without meta group
    bool explicit_vr = true;
    std::vector<DicomEvent> events;
};

/// Parses the whole file into events; an Error names the byte offset and tag.
[[nodiscard]] Error parse_dicom(std::string_view bytes, const std::string& file, DicomParse& out);

/// "(3006,0050)".
[[nodiscard]] std::string tag_string(std::uint32_t tag);

/// An error at a byte offset (and tag, when tag != 0) of a file.
[[nodiscard]] Error dicom_error(ErrorCode code, const std::string& file, std::size_t offset,
                                std::uint32_t tag, const std::string& message);

}  // namespace cmbg::detail
