// report_internal.hpp — pieces shared by the report writer's files (not
// installed): SVG drawing primitives (report_svg.cpp), the per-slab sections
// (report_slab.cpp), the 3D view and Reeb graph (report_view.cpp); the page
// is assembled in report_page.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cmbg/report.hpp"

namespace cmbg::detail {

/// Side of a square SVG panel in pixels, and its margin.
inline constexpr double kPanelPx = 360.0;
inline constexpr double kPanelMarginPx = 14.0;

/// HTML/XML text escaping (&, <, >, ").
[[nodiscard]] std::string escape_html(std::string_view s);
/// A number with fixed decimals, "-0" printed as "0" (deterministic).
[[nodiscard]] std::string fmt(double v, int decimals = 2);
/// The colour of group / call k (golden-angle hues), as CSS hsl().
[[nodiscard]] std::string group_colour(std::uint32_t k);
/// Contour label as in the paper: letters below (A, B, .. Z, AA, ..), numbers above (1, 2, ..).
[[nodiscard]] std::string contour_label(std::uint32_t c, bool lower);

/// An SVG panel mapping a world box (the slab's contours) onto kPanelPx
/// square pixels, y up, aspect kept.
class SvgPanel {
public:
    SvgPanel(const Box2& world, std::string css_class);
    /// Pixel coordinates of a world point (clamped far outside the panel).
    [[nodiscard]] Point2 px(Point2 p) const;
    /// "x,y" of px(p).
    [[nodiscard]] std::string xy(Point2 p) const;
    /// Path data of a closed ring.
    [[nodiscard]] std::string ring_path(const Ring& ring) const;
    /// Path data of a ring of sub's vertex ids.
    [[nodiscard]] std::string id_ring_path(const std::vector<Point2>& points,
                                           const std::uint32_t* ids, std::size_t n) const;
    /// Appends raw SVG markup.
    void raw(std::string_view s) { body_ += s; }
    /// A text label at a world point.
    void label(Point2 p, std::string_view text, std::string_view css_class);
    /// A dot at a world point.
    void dot(Point2 p, double radius_px, std::string_view css_class);
    /// The complete <svg> element.
    [[nodiscard]] std::string finish() const;

private:
    Point2 origin_{};
    double scale_ = 1.0;
    std::string class_, body_;
};

/// Everything the sections need to know about one slab.
struct SlabView {
    int k = 0;                          ///< index in ReconstructReport::slabs
    const SlabReport* report = nullptr;
    const SlabTrace* trace = nullptr;
    const SliceTrace* lower = nullptr;  ///< null: the virtual empty slice
    const SliceTrace* upper = nullptr;
    int lower_index = -1, upper_index = 0;
    bool over_budget = false;           ///< the page's DT budget is spent: no DT / footprint
};

/// The <section> of one slab.
[[nodiscard]] std::string slab_section(const SlabView& v, const ReportOptions& options);

/// The 3D view (canvas + script with the mesh data) of the whole result.
[[nodiscard]] std::string mesh_view(const Reconstruction& r, const ReconstructTrace& trace,
                                    const ReportOptions& options);

/// The Reeb graph of the stack as an SVG figure.
[[nodiscard]] std::string reeb_graph_svg(const ReconstructReport& report,
                                         const ReconstructTrace& trace);

}  // namespace cmbg::detail
