// report_svg.cpp — SVG drawing primitives of the teaching report
// (report_internal.hpp): world-to-pixel panels, paths, labels, colours,
// deterministic number formatting.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report_internal.hpp"

namespace cmbg::detail {
namespace {

/// Pixel coordinates beyond this are clamped (far Voronoi vertices, rays).
constexpr double kClampPx = 1e5;
/// Hue step between consecutive group colours (degrees): the golden angle.
constexpr double kGoldenAngle = 137.50776405;
constexpr int kLetters = 26;

}  // namespace

std::string escape_html(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string fmt(double v, int decimals) {
    if (!std::isfinite(v)) return "0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
        while (!s.empty() && s.back() == '0') s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

std::string group_colour(std::uint32_t k) {
    const double hue = std::fmod(20.0 + kGoldenAngle * k, 360.0);
    return "hsl(" + fmt(hue, 1) + ",70%,48%)";
}

std::string contour_label(std::uint32_t c, bool lower) {
    if (!lower) return std::to_string(c + 1);
    std::string s;
    for (std::uint32_t n = c + 1; n > 0; n = (n - 1) / kLetters)
        s.insert(s.begin(), static_cast<char>('A' + (n - 1) % kLetters));
    return s;
}

SvgPanel::SvgPanel(const Box2& world, std::string css_class) : class_(std::move(css_class)) {
    const double inner = kPanelPx - 2.0 * kPanelMarginPx;
    double w = world.empty() ? 1.0 : std::max(world.width(), world.height());
    if (!(w > 0.0)) w = 1.0;
    scale_ = inner / w;
    const double cx = world.empty() ? 0.0 : 0.5 * (world.lo.x + world.hi.x);
    const double cy = world.empty() ? 0.0 : 0.5 * (world.lo.y + world.hi.y);
    origin_ = {cx, cy};
}

Point2 SvgPanel::px(Point2 p) const {
    const double x = kPanelPx * 0.5 + (p.x - origin_.x) * scale_;
    const double y = kPanelPx * 0.5 - (p.y - origin_.y) * scale_;
    return {std::clamp(x, -kClampPx, kClampPx), std::clamp(y, -kClampPx, kClampPx)};
}

std::string SvgPanel::xy(Point2 p) const {
    const Point2 q = px(p);
    return fmt(q.x) + "," + fmt(q.y);
}

std::string SvgPanel::ring_path(const Ring& ring) const {
    std::string d;
    for (std::size_t i = 0; i < ring.size(); ++i) d += (i ? "L" : "M") + xy(ring[i]);
    if (!ring.empty()) d += "Z";
    return d;
}

std::string SvgPanel::id_ring_path(const std::vector<Point2>& points, const std::uint32_t* ids,
                                   std::size_t n) const {
    std::string d;
    for (std::size_t i = 0; i < n; ++i) d += (i ? "L" : "M") + xy(points[ids[i]]);
    if (n) d += "Z";
    return d;
}

void SvgPanel::label(Point2 p, std::string_view text, std::string_view css_class) {
    const Point2 q = px(p);
    body_ += "<text class=\"" + std::string(css_class) + "\" x=\"" + fmt(q.x) + "\" y=\"" +
             fmt(q.y) + "\">" + escape_html(text) + "</text>";
}

void SvgPanel::dot(Point2 p, double radius_px, std::string_view css_class) {
    const Point2 q = px(p);
    body_ += "<circle class=\"" + std::string(css_class) + "\" cx=\"" + fmt(q.x) + "\" cy=\"" +
             fmt(q.y) + "\" r=\"" + fmt(radius_px, 1) + "\"/>";
}

std::string SvgPanel::finish() const {
    const std::string s = fmt(kPanelPx, 0);
    return "<svg class=\"" + class_ + "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + s +
           "\" height=\"" + s + "\" viewBox=\"0 0 " + s + " " + s + "\">" + body_ + "</svg>";
}

}  // namespace cmbg::detail
