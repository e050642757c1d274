// test_dicom_writer.hpp — a tiny DICOM writer for the reader's tests: explicit
// or implicit VR little endian, sequences and items of defined or undefined
// length, nested to any depth; and an RT-STRUCT builder on top of it. The
// files it makes are known content, so the reader's output can be compared
// with what went in (independently of the reader).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "cmbg/geometry.hpp"

namespace dcmw {

constexpr const char* kExplicitLE = "1.2.840.10008.1.2.1";
constexpr const char* kImplicitLE = "1.2.840.10008.1.2";
constexpr std::uint32_t kUndefined = 0xFFFFFFFFu;

inline void put16(std::string& s, std::uint32_t v) {
    s += static_cast<char>(v & 0xFF);
    s += static_cast<char>((v >> 8) & 0xFF);
}
inline void put32(std::string& s, std::uint32_t v) {
    put16(s, v & 0xFFFF);
    put16(s, v >> 16);
}
inline void put_tag(std::string& s, std::uint32_t tag) {
    put16(s, tag >> 16);
    put16(s, tag & 0xFFFF);
}
inline void patch32(std::string& s, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

inline bool long_vr(const std::string& vr) {
    for (const char* v : {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"})
        if (vr == v) return true;
    return false;
}

/// Writes a data set; sequences and items are opened and closed like brackets.
class Writer {
public:
    explicit Writer(bool explicit_vr) : explicit_(explicit_vr) {}

    /// One element; the value is padded to even length with pad.
    void element(std::uint32_t tag, const std::string& vr, std::string value, char pad = ' ') {
        if (value.size() % 2) value += pad;
        header(tag, vr, static_cast<std::uint32_t>(value.size()));
        out += value;
    }
    /// An element header with any declared length (for malformed files).
    void header(std::uint32_t tag, const std::string& vr, std::uint32_t len) {
        put_tag(out, tag);
        if (!explicit_) {
            put32(out, len);
        } else if (long_vr(vr)) {
            out += vr;
            put16(out, 0);
            put32(out, len);
        } else {
            out += vr;
            put16(out, len);
        }
    }
    void begin_sequence(std::uint32_t tag, bool undefined) {
        header(tag, "SQ", undefined ? kUndefined : 0);
        open_.push_back({out.size() - 4, out.size(), undefined, kSeqDelim});
    }
    void begin_item(bool undefined) {
        put_tag(out, 0xFFFEE000u);
        put32(out, undefined ? kUndefined : 0);
        open_.push_back({out.size() - 4, out.size(), undefined, kItemDelim});
    }
    /// Closes the innermost open sequence or item.
    void end() {
        const Open o = open_.back();
        open_.pop_back();
        if (o.undefined) {
            put_tag(out, o.delimiter);
            put32(out, 0);
        } else {
            patch32(out, o.length_at, static_cast<std::uint32_t>(out.size() - o.body));
        }
    }
    std::size_t depth() const { return open_.size(); }

    std::string out;

private:
    static constexpr std::uint32_t kSeqDelim = 0xFFFEE0DDu, kItemDelim = 0xFFFEE00Du;
    struct Open {
        std::size_t length_at, body;
        bool undefined;
        std::uint32_t delimiter;
    };
    bool explicit_;
    std::vector<Open> open_;
};

/// Preamble, "DICM" and a file meta group naming the transfer syntax.
inline std::string part10(const std::string& data_set, const std::string& syntax) {
    Writer meta(true);
    meta.element(0x00020001u, "OB", std::string("\0\1", 2));
    meta.element(0x00020002u, "UI", "1.2.840.10008.5.1.4.1.1.481.3", '\0');
    meta.element(0x00020010u, "UI", syntax, '\0');
    Writer group(true);
    group.element(0x00020000u, "UL", std::string("\0\0\0\0", 4));
    std::string g = group.out;
    patch32(g, g.size() - 4, static_cast<std::uint32_t>(meta.out.size()));
    return std::string(128, '\0') + "DICM" + g + meta.out + data_set;
}

// ---- RT-STRUCT --------------------------------------------------------------

struct Contour {
    std::string type = "CLOSED_PLANAR";
    std::vector<cmbg::Point3> points;
    long declared = -2;       ///< Number of Contour Points; -2: the true count, -1: omitted
    std::string data;         ///< Contour Data text; empty: formatted from points
};

struct Roi {
    long number = 1;
    std::string name;
    std::vector<Contour> contours;
};

struct Style {
    bool explicit_vr = true;
    bool undefined = false;   ///< undefined lengths for every sequence and item
    bool decorate = true;     ///< unrelated elements and a 3-deep skipped sequence around
};

/// x\y\z\... with every double printed exactly (%.17g reads back bitwise).
inline std::string ds_list(const std::vector<cmbg::Point3>& pts) {
    std::string s;
    char buf[40];
    for (const cmbg::Point3& p : pts)
        for (double v : {p.x, p.y, p.z}) {
            if (!s.empty()) s += '\\';
            std::snprintf(buf, sizeof buf, "%.17g", v);
            s += buf;
        }
    return s;
}

/// An RT-STRUCT data set of rois (and the top-level element boundaries).
inline std::string rtstruct_data_set(const std::vector<Roi>& rois, const Style& st,
                                     std::vector<std::size_t>* boundaries = nullptr) {
    Writer w(st.explicit_vr);
    auto mark = [&] {
        if (boundaries && w.depth() == 0) boundaries->push_back(w.out.size());
    };
    mark();  // the empty data set is a valid (if useless) file
    if (st.decorate) {
        w.element(0x00080016u, "UI", "1.2.840.10008.5.1.4.1.1.481.3", '\0');
        mark();
        w.element(0x00080060u, "CS", "RTSTRUCT");
        mark();
        // Referenced Frame of Reference Sequence: three levels of nesting, skipped.
        w.begin_sequence(0x30060010u, st.undefined);
        w.begin_item(st.undefined);
        w.element(0x00200052u, "UI", "1.2.3", '\0');
        w.begin_sequence(0x30060012u, st.undefined);
        w.begin_item(st.undefined);
        w.begin_sequence(0x30060014u, st.undefined);
        w.begin_item(st.undefined);
        w.element(0x0020000Eu, "UI", "1.2.3.4", '\0');
        w.end();
        w.end();
        w.end();
        w.end();
        w.end();
        w.end();
        mark();
    }
    w.begin_sequence(0x30060020u, st.undefined);
    for (const Roi& r : rois) {
        w.begin_item(st.undefined);
        w.element(0x30060022u, "IS", std::to_string(r.number));
        w.element(0x30060026u, "LO", r.name);
        if (st.decorate) w.element(0x30060036u, "CS", "MANUAL");
        w.end();
    }
    w.end();
    mark();
    w.begin_sequence(0x30060039u, st.undefined);
    for (const Roi& r : rois) {
        w.begin_item(st.undefined);
        if (st.decorate) w.element(0x3006002Au, "IS", "255\\0\\0");
        w.begin_sequence(0x30060040u, st.undefined);
        for (const Contour& c : r.contours) {
            w.begin_item(st.undefined);
            if (st.decorate) {  // Contour Image Sequence: nested, skipped
                w.begin_sequence(0x30060016u, st.undefined);
                w.begin_item(st.undefined);
                w.element(0x00081155u, "UI", "1.2.3.5", '\0');
                w.end();
                w.end();
            }
            w.element(0x30060042u, "CS", c.type);
            const long n = c.declared == -2 ? static_cast<long>(c.points.size()) : c.declared;
            if (n >= 0) w.element(0x30060046u, "IS", std::to_string(n));
            w.element(0x30060050u, "DS", c.data.empty() ? ds_list(c.points) : c.data);
            w.end();
        }
        w.end();
        w.element(0x30060084u, "IS", std::to_string(r.number));
        w.end();
    }
    w.end();
    mark();
    return w.out;
}

/// A whole Part 10 RT-STRUCT file.
inline std::string rtstruct_file(const std::vector<Roi>& rois, const Style& st = {},
                                 std::vector<std::size_t>* boundaries = nullptr) {
    const std::string body = rtstruct_data_set(rois, st, boundaries);
    const std::string file = part10(body, st.explicit_vr ? kExplicitLE : kImplicitLE);
    if (boundaries)
        for (std::size_t& b : *boundaries) b += file.size() - body.size();
    return file;
}

/// A square contour of side 2a centred at (cx, cy) at height z.
inline Contour square(double cx, double cy, double a, double z) {
    Contour c;
    c.points = {{cx - a, cy - a, z}, {cx + a, cy - a, z}, {cx + a, cy + a, z}, {cx - a, cy + a, z}};
    return c;
}

}  // namespace dcmw
