// dicom_parse.cpp — the byte level of the DICOM reader (dicom.hpp): preamble,
// file meta group, transfer syntax, and the data set walked element by
// element with an explicit stack of open sequences and items (DICOM PS3.5
// §7.1 data elements, §7.5 nesting of data sets, §A transfer syntaxes).
//
// Conventions: all integers little endian. An element header is
//
//   explicit VR, short form:  tag(4) VR(2) len(2)           value   (8-byte header)
//   explicit VR, long form:   tag(4) VR(2) 0000 len(4)      value   (12-byte header;
//                             VRs OB OD OF OL OV OW SQ SV UC UN UR UT UV)
//   implicit VR:              tag(4) len(4)                 value   (8-byte header)
//   item / delimiters:        FFFE,E000 / E00D / E0DD  len(4)       (always 8 bytes)
//
// Every frame (data set, sequence, item) has an end (its declared length, or
// undefined) and a limit: the end of the innermost enclosing frame of defined
// length (or the file). A length is accepted only if it fits before the
// limit, so nothing is ever read or allocated past the bytes that exist.
#include <cstring>

#include "cmbg/dicom.hpp"
#include "dicom_internal.hpp"

namespace cmbg::detail {
namespace {

constexpr std::size_t kNoEnd = static_cast<std::size_t>(-1);  ///< undefined-length frame
constexpr std::size_t kMagicSize = 4;                          ///< "DICM"
constexpr std::size_t kShortHeader = 8;
constexpr std::size_t kLongHeader = 12;
/// Declared lengths from here up are reported as LimitExceeded (absurd for
/// any RT-STRUCT, typical of garbage) rather than as a truncated file.
constexpr std::uint32_t kHugeLength = 1u << 31;

constexpr const char* kImplicitLittle = "1.2.840.10008.1.2";
constexpr const char* kExplicitLittle = "1.2.840.10008.1.2.1";
constexpr const char* kExplicitBig = "1.2.840.10008.1.2.2";
constexpr const char* kDeflated = "1.2.840.10008.1.2.1.99";

std::uint16_t u16(std::string_view b, std::size_t at) {
    return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) |
                                      (static_cast<unsigned char>(b[at + 1]) << 8));
}

std::uint32_t u32(std::string_view b, std::size_t at) {
    return static_cast<std::uint32_t>(u16(b, at)) | (static_cast<std::uint32_t>(u16(b, at + 2)) << 16);
}

std::uint32_t tag_at(std::string_view b, std::size_t at) {
    return (static_cast<std::uint32_t>(u16(b, at)) << 16) | u16(b, at + 2);
}

/// Whether two bytes are a VR: two upper-case letters (PS3.5 §6.2).
bool is_vr(std::string_view b, std::size_t at) {
    return b[at] >= 'A' && b[at] <= 'Z' && b[at + 1] >= 'A' && b[at + 1] <= 'Z';
}

/// The explicit VRs with a 2-byte reserved field and a 4-byte length.
bool is_long_vr(std::string_view vr) {
    static constexpr const char* kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                            "SV", "UC", "UN", "UR", "UT", "UV"};
    for (const char* v : kLong)
        if (vr == v) return true;
    return false;
}

/// Implicit VR: whether a tag is one of the sequences cmbg must descend into
/// (other sequences of defined length are skipped whole like any element).
bool is_known_sequence(std::uint32_t tag) {
    return tag == kTagStructureSetRoiSequence || tag == kTagRoiContourSequence ||
           tag == kTagContourSequence;
}

/// A UID value without its padding (NUL or space).
std::string trim_uid(std::string_view v) {
    while (!v.empty() && (v.back() == '\0' || v.back() == ' ')) v.remove_suffix(1);
    while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
    return std::string(v);
}

struct Frame {
    enum class Kind : std::uint8_t { DataSet, Sequence, Item };
    Kind kind = Kind::DataSet;
    std::uint32_t tag = 0;     ///< the sequence's tag (items: their sequence's)
    std::size_t start = 0;     ///< byte offset of its header
    std::size_t end = kNoEnd;  ///< one past its last byte; kNoEnd when undefined
    std::size_t limit = 0;     ///< bytes available to it
    int items = 0;             ///< Sequence: items seen; Item: its index
};

const char* frame_name(Frame::Kind k) {
    return k == Frame::Kind::Sequence ? "sequence" : k == Frame::Kind::Item ? "item" : "data set";
}

/// The data-set walker: one pass, first error wins.
class Walker {
public:
    Walker(std::string_view bytes, const std::string& file, bool explicit_vr,
           std::vector<DicomEvent>& events)
        : b_(bytes), file_(file), explicit_(explicit_vr), events_(events) {}

    Error run(std::size_t pos) {
        Frame root;
        root.end = b_.size();
        root.limit = b_.size();
        root.start = pos;
        stack_.push_back(root);
        while (!stack_.empty()) {
            const Frame f = stack_.back();
            if (f.end != kNoEnd && pos == f.end) {
                close(f, pos);
                continue;
            }
            if (pos >= f.limit)
                return dicom_error(ErrorCode::Truncated, file_, pos, f.tag,
                                   std::string("the ") + (f.limit == b_.size() ? "file" : "enclosing item") +
                                       " ends inside the undefined-length " + frame_name(f.kind) +
                                       " opened at byte " + std::to_string(f.start));
            if (f.limit - pos < kShortHeader)
                return dicom_error(ErrorCode::Truncated, file_, pos, 0,
                                   "an element header needs 8 bytes, only " +
                                       std::to_string(f.limit - pos) + " remain in the " +
                                       frame_name(f.kind));
            const std::uint32_t tag = tag_at(b_, pos);
            Error e = f.kind == Frame::Kind::Sequence ? in_sequence(tag, pos) : in_data_set(tag, pos);
            if (!e.ok()) return e;
        }
        return Error{};
    }

private:
    /// Pops the frame that ends at pos and reports its end.
    void close(const Frame& f, std::size_t pos) {
        stack_.pop_back();
        if (f.kind == Frame::Kind::DataSet) return;
        DicomEvent ev;
        ev.kind = f.kind == Frame::Kind::Sequence ? DicomEvent::Kind::SequenceEnd : DicomEvent::Kind::ItemEnd;
        ev.tag = f.tag;
        ev.offset = pos;
        ev.item = f.kind == Frame::Kind::Item ? f.items : -1;
        events_.push_back(ev);
    }

    /// Inside a sequence: an item or the sequence delimiter.
    Error in_sequence(std::uint32_t tag, std::size_t& pos) {
        Frame& seq = stack_.back();
        const std::uint32_t len = u32(b_, pos + 4);
        if (tag == kTagSequenceDelimiter) {
            if (seq.end != kNoEnd)
                return dicom_error(ErrorCode::Syntax, file_, pos, tag,
                                   "a sequence delimiter inside the defined-length sequence " +
                                       tag_string(seq.tag) + " opened at byte " + std::to_string(seq.start));
            if (len != 0)
                return dicom_error(ErrorCode::Syntax, file_, pos, tag,
                                   "a sequence delimiter with length " + std::to_string(len) + " (must be 0)");
            const Frame f = seq;
            pos += kShortHeader;
            close(f, pos);
            return Error{};
        }
        if (tag != kTagItem)
            return dicom_error(ErrorCode::Syntax, file_, pos, tag,
                               "expected an item (FFFE,E000) in the sequence " + tag_string(seq.tag) +
                                   " opened at byte " + std::to_string(seq.start));
        Frame item;
        item.kind = Frame::Kind::Item;
        item.tag = seq.tag;
        item.start = pos;
        item.items = seq.items++;
        item.limit = seq.limit;
        if (len != kUndefinedLength) {
            if (Error e = check_length(len, pos, kShortHeader, seq.limit, tag); !e.ok()) return e;
            item.end = pos + kShortHeader + len;
            item.limit = item.end;
        }
        DicomEvent ev;
        ev.kind = DicomEvent::Kind::ItemBegin;
        ev.tag = seq.tag;
        ev.offset = pos;
        ev.item = item.items;
        events_.push_back(ev);
        stack_.push_back(item);
        pos += kShortHeader;
        return Error{};
    }

    /// Inside a data set or an item: an element, a sequence, or the item delimiter.
    Error in_data_set(std::uint32_t tag, std::size_t& pos) {
        const Frame& f = stack_.back();
        if (tag == kTagItemDelimiter) {
            if (f.kind != Frame::Kind::Item || f.end != kNoEnd)
                return dicom_error(ErrorCode::Syntax, file_, pos, tag,
                                   std::string("an item delimiter outside an undefined-length item (in the ") +
                                       frame_name(f.kind) + " opened at byte " + std::to_string(f.start) + ")");
            if (u32(b_, pos + 4) != 0)
                return dicom_error(ErrorCode::Syntax, file_, pos, tag, "an item delimiter with nonzero length");
            const Frame done = f;
            pos += kShortHeader;
            close(done, pos);
            return Error{};
        }
        if ((tag >> 16) == 0xFFFEu)
            return dicom_error(ErrorCode::Syntax, file_, pos, tag,
                               std::string("an item or delimiter tag directly in a ") + frame_name(f.kind));
        std::string_view vr;
        std::uint32_t len = 0;
        std::size_t header = kShortHeader;
        if (explicit_) {
            if (!is_vr(b_, pos + 4))
                return dicom_error(ErrorCode::Syntax, file_, pos, tag, "expected a VR (two capital letters)");
            vr = b_.substr(pos + 4, 2);
            if (is_long_vr(vr)) {
                if (f.limit - pos < kLongHeader)
                    return dicom_error(ErrorCode::Truncated, file_, pos, tag,
                                       "the 12-byte header of a " + std::string(vr) + " element is cut off");
                len = u32(b_, pos + 8);
                header = kLongHeader;
            } else {
                len = u16(b_, pos + 6);
            }
        } else {
            len = u32(b_, pos + 4);
        }
        const bool sequence = explicit_ ? vr == "SQ" : (is_known_sequence(tag) || len == kUndefinedLength);
        if (sequence) return open_sequence(tag, len, header, pos);
        if (len == kUndefinedLength)
            return dicom_error(ErrorCode::Unsupported, file_, pos, tag,
                               "undefined length on a " + std::string(vr) +
                                   " element (encapsulated data is not supported)");
        if (Error e = check_length(len, pos, header, f.limit, tag); !e.ok()) return e;
        if ((tag >> 16) == kGroupRtStruct) {
            DicomEvent ev;
            ev.kind = DicomEvent::Kind::Element;
            ev.tag = tag;
            ev.offset = pos;
            ev.value = b_.substr(pos + header, len);
            events_.push_back(ev);
        }
        pos += header + len;
        return Error{};
    }

    /// A sequence header at pos: pushes its frame, bounded by kDicomMaxDepth.
    Error open_sequence(std::uint32_t tag, std::uint32_t len, std::size_t header, std::size_t& pos) {
        int depth = 0;
        for (const Frame& g : stack_) depth += g.kind == Frame::Kind::Sequence;
        if (depth >= kMaxDepth)
            return dicom_error(ErrorCode::LimitExceeded, file_, pos, tag,
                               "sequences nested deeper than " + std::to_string(kMaxDepth));
        Frame seq;
        seq.kind = Frame::Kind::Sequence;
        seq.tag = tag;
        seq.start = pos;
        seq.limit = stack_.back().limit;
        if (len != kUndefinedLength) {
            if (Error e = check_length(len, pos, header, seq.limit, tag); !e.ok()) return e;
            seq.end = pos + header + len;
            seq.limit = seq.end;
        }
        DicomEvent ev;
        ev.kind = DicomEvent::Kind::SequenceBegin;
        ev.tag = tag;
        ev.offset = pos;
        events_.push_back(ev);
        stack_.push_back(seq);
        pos += header;
        return Error{};
    }

    /// A declared length must be even and fit between the header and limit.
    Error check_length(std::uint32_t len, std::size_t pos, std::size_t header, std::size_t limit,
                       std::uint32_t tag) const {
        const std::size_t room = limit - pos >= header ? limit - pos - header : 0;
        if (len > room)
            return dicom_error(len >= kHugeLength ? ErrorCode::LimitExceeded : ErrorCode::Truncated, file_, pos,
                               tag,
                               "declared length " + std::to_string(len) + " exceeds the " +
                                   std::to_string(room) + " bytes that remain in the " +
                                   (limit == b_.size() ? std::string("file") : std::string("enclosing item")));
        if (len % 2 != 0)
            return dicom_error(ErrorCode::Syntax, file_, pos, tag,
                               "odd length " + std::to_string(len) + " (DICOM values have even length)");
        return Error{};
    }

    static constexpr int kMaxDepth = kDicomMaxDepth;
    std::string_view b_;
    const std::string& file_;
    bool explicit_;
    std::vector<DicomEvent>& events_;
    std::vector<Frame> stack_;
};

/// Reads the file meta group (explicit VR LE) from pos; sets the transfer syntax.
Error read_meta(std::string_view b, const std::string& file, std::size_t& pos, std::string& syntax) {
    bool found = false;
    while (b.size() - pos >= kShortHeader && u16(b, pos) == kGroupMeta) {
        const std::uint32_t tag = tag_at(b, pos);
        if (!is_vr(b, pos + 4))
            return dicom_error(ErrorCode::Syntax, file, pos, tag,
                               "expected a VR in the file meta group (always explicit VR)");
        const std::string_view vr = b.substr(pos + 4, 2);
        std::size_t header = kShortHeader;
        std::uint32_t len = u16(b, pos + 6);
        if (is_long_vr(vr)) {
            if (b.size() - pos < kLongHeader)
                return dicom_error(ErrorCode::Truncated, file, pos, tag, "a meta element header is cut off");
            header = kLongHeader;
            len = u32(b, pos + 8);
        }
        if (len == kUndefinedLength || len > b.size() - pos - header)
            return dicom_error(len >= kHugeLength ? ErrorCode::LimitExceeded : ErrorCode::Truncated,
                               file, pos, tag,
                               "declared length " + std::to_string(len) + " exceeds the " +
                                   std::to_string(b.size() - pos - header) + " bytes that remain in the file");
        if (tag == kTagTransferSyntax) {
            syntax = trim_uid(b.substr(pos + header, len));
            found = true;
        }
        pos += header + len;
    }
    if (!found)
        return dicom_error(ErrorCode::Syntax, file, pos, kTagTransferSyntax,
                           "the file meta group has no Transfer Syntax UID");
    return Error{};
}

}  // namespace

std::string tag_string(std::uint32_t tag) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string s = "(gggg,eeee)";
    for (int i = 0; i < 4; ++i) {
        s[static_cast<std::size_t>(1 + i)] = kHex[(tag >> (28 - 4 * i)) & 0xFu];
        s[static_cast<std::size_t>(6 + i)] = kHex[(tag >> (12 - 4 * i)) & 0xFu];
    }
    return s;
}

Error dicom_error(ErrorCode code, const std::string& file, std::size_t offset, std::uint32_t tag,
                  const std::string& message) {
    Location where;
    where.file = file;
    std::string m = "byte " + std::to_string(offset);
    if (tag != 0) m += ", tag " + tag_string(tag);
    return make_error(code, where, m + ": " + message);
}

Error parse_dicom(std::string_view b, const std::string& file, DicomParse& out) {
    out = DicomParse{};
    std::size_t pos = 0;
    const bool part10 = b.size() >= kDicomPreambleSize + kMagicSize &&
                        std::memcmp(b.data() + kDicomPreambleSize, "DICM", kMagicSize) == 0;
    const std::uint16_t first_group = b.size() >= kShortHeader ? u16(b, 0) : 0;
    if (part10) {
        pos = kDicomPreambleSize + kMagicSize;
    } else if (first_group != kGroupMeta && first_group != kRawDataSetGroup) {
        return dicom_error(ErrorCode::Syntax, file, kDicomPreambleSize, 0,
                           "not a DICOM file: no 'DICM' after the 128-byte preamble");
    }
    if (part10 || first_group == kGroupMeta) {
        if (Error e = read_meta(b, file, pos, out.transfer_syntax); !e.ok()) return e;
        const std::string& ts = out.transfer_syntax;
        if (ts == kImplicitLittle) {
            out.explicit_vr = false;
        } else if (ts == kExplicitLittle) {
            out.explicit_vr = true;
        } else {
            const std::string what = ts == kExplicitBig ? "explicit VR big endian"
                                     : ts == kDeflated  ? "deflated explicit VR little endian"
                                                        : "a compressed or unknown transfer syntax";
            return dicom_error(ErrorCode::Unsupported, file, pos, kTagTransferSyntax,
                               "transfer syntax " + ts + " (" + what +
                                   ") is not supported; only implicit and explicit VR little endian");
        }
    } else {
        out.explicit_vr = is_vr(b, 4);  // a raw data set: guess from its first element
    }
    Walker walker(b, file, out.explicit_vr, out.events);
    return walker.run(pos);
}

}  // namespace cmbg::detail
