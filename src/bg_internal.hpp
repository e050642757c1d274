// bg_internal.hpp — pieces shared by the files of the BG stage (not installed).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "cmbg/bg.hpp"

namespace cmbg::detail {

/// Vertex positions of the outward face opposite v[f] of a positively
/// oriented tetrahedron (counter-clockwise seen from outside).
inline constexpr int kOutwardFace[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

inline std::array<std::uint32_t, 3> outward_face(const SlabTet& t, int f) {
    return {t.v[kOutwardFace[f][0]], t.v[kOutwardFace[f][1]], t.v[kOutwardFace[f][2]]};
}

/// Is the triangle in a slice plane (all three vertices on one slice)?
inline bool planar_face(const std::array<std::uint32_t, 3>& tri, std::uint32_t nlo) {
    const int nl = (tri[0] < nlo) + (tri[1] < nlo) + (tri[2] < nlo);
    return nl == 3 || nl == 0;
}

/// Elimination rules 1-5 (bg_eliminate.cpp): fills out.kept and the counters.
void eliminate(const SliceTriangulation& lower, const SliceTriangulation& upper,
               const SlabTetrahedra& slab, SlabSurface& out);

// ---- insphere on lifted slab points ------------------------------------
//
// Every slab vertex is lifted to z = 0 or z = 1, so z^2 = z. In the 5x5
// determinant with rows (x, y, z, x^2 + y^2 + z^2, 1) (whose sign is
// insphere's) subtracting the z column from the lift column leaves
// w = x^2 + y^2, and translating x, y by a point's x, y is another column
// operation. Every insphere call of the slab builder has three points r1,
// r2, r3 on one plane and two, s1, s2, on the other (the face of a
// tetrahedron off the slice planes has 2 + 1 vertices, and the two
// candidates compared are both on the single vertex's plane, or one on
// each). Expanding with r3 as origin (primes: x, y minus r3's):
//
//   insphere(r1, r2, s1, s2, r3) = sigma * (I(s2) - I(s1)),
//   I(s) = incircle(r1, r2, s, r3) = |r1'|^2 (r2' x s') - |r2'|^2 (r1' x s')
//                                    + |s'|^2 (r1' x r2'),
//   sigma = z(s) - z(r) = +1 when r1, r2, r3 are lower, -1 when upper,
//
// i.e. with a = r1', b = r2', c = s1', d = s2' and [pq] = p x q,
//
//   D = (|d|^2 - |c|^2) [ab] + |b|^2 ([ac] - [ad]) + |a|^2 ([bd] - [bc]):
//
// 18 products instead of insphere's 40, and a permanent without absolute
// values. Any argument order is brought to
// (r1, r2, s1, s2, r3) by a permutation whose sign is tabulated per
// pattern of lower / upper arguments (kLiftedInsphere).
//
// Error bound of this evaluation (Shewchuk's method: bound the rounding of
// each operation; eps = 2^-53, g_k = (1 + eps)^k - 1, exact values unmarked,
// M_pq = |p_x q_y| + |q_x p_y| with exact differences, l_p = |p|^2):
//   - the 8 differences are rounded once; a product of two of them carries
//     relative error <= g_3; a minor [pq] = P1 - P2 is off by <= g_4 M_pq
//     (and |[pq]~| <= (1 + eps)^4 M_pq); a lift l_p (a sum of two squares,
//     all terms positive) is off by a relative g_4;
//   - (l_d - l_c)~ is off by <= g_5 (l_d + l_c), and ([ac] - [ad])~ by
//     <= g_5 (M_ac + M_ad), likewise ([bd] - [bc])~;
//   - each of the three terms, a product of such a difference (error g_5,
//     magnitude <= (1 + eps)^5 of its bound) and a minor or lift (g_4,
//     magnitude <= (1 + eps)^4), rounded, is off by <= g_10 P_k, with
//     P_1 = (l_d + l_c) M_ab, P_2 = l_b (M_ac + M_ad), P_3 = l_a (M_bd + M_bc);
//   - the sum (t1 + t2) + t3 (depth 2) gives |D~ - D| <= g_12 P,
//     P = P_1 + P_2 + P_3.
// The permanent needs no absolute values: M_pq <= (l_p + l_q) / 2 (AM-GM:
// |p_x q_y| <= (p_x^2 + q_y^2) / 2), hence
//   P <= (l_a + l_b)(l_c + l_d) + 2 l_a l_b =: P'.
// P' is computed from the rounded lifts (each >= (1 - g_4) of its exact
// value) with 4 more roundings on any path, so P' <= P'~ / ((1 - g_4)^2
// (1 - eps)^4); err = bound * P'~ is rounded once more. In all
// g_12 / ((1 - g_4)^2 (1 - eps)^5) = 12 eps + 222 eps^2 + O(eps^3), which
// (12 + 512 eps) eps exceeds. (P' is at most a few times P on the builder's
// calls; the filter gives up in only a few more near-degenerate cases.)
// Underflow (as in predicates.hpp): 10 cross products (each multiplied by a
// lift or a sum of two), 8 squares (each by a minor or a sum of two) and 3
// final products (by 1) may each be off by 2^-1075, in all at most
// 4 * 2^-1075 * (1 + L + M) with L the sum of the lifts and M that of the
// minors' magnitudes, M <= 1.5 L by the same AM-GM step: mass = 1 + 3 L
// bounds it (with a factor 2 to spare for the roundings around).
inline constexpr double kLiftedInsphereBound =
    (12.0 + 512.0 * kEpsilon) * kEpsilon + kUnderflowSlack;

/// Per pattern of arguments in the lower plane (bit i: argument i has
/// z = 0): the argument positions r1, r2, s1, s2, r3 (majority plane r,
/// ascending; minority s, ascending) and sign(permutation) * sigma; sign 0
/// when the pattern is not a 3 + 2 split.
struct LiftedInsphereCase {
    std::uint8_t pos[5] = {0, 0, 0, 0, 0};
    int sign = 0;
};
struct LiftedInsphereTable {
    LiftedInsphereCase entry[32];
    constexpr LiftedInsphereTable() : entry() {
        for (unsigned m = 0; m < 32; ++m) {
            int lower = 0;
            for (int i = 0; i < 5; ++i) lower += (m >> i) & 1u;
            if (lower != 2 && lower != 3) continue;
            const unsigned majority = lower == 3 ? m : (~m & 31u);
            const int sigma = lower == 3 ? 1 : -1;
            int r[3] = {0, 0, 0}, s[2] = {0, 0}, nr = 0, ns = 0;
            for (int i = 0; i < 5; ++i) {
                if ((majority >> i) & 1u)
                    r[nr++] = i;
                else
                    s[ns++] = i;
            }
            const int order[5] = {r[0], r[1], s[0], s[1], r[2]};
            int inversions = 0;
            for (int i = 0; i < 5; ++i)
                for (int j = i + 1; j < 5; ++j) inversions += order[i] > order[j] ? 1 : 0;
            for (int i = 0; i < 5; ++i) entry[m].pos[i] = static_cast<std::uint8_t>(order[i]);
            entry[m].sign = (inversions % 2 == 0 ? 1 : -1) * sigma;
        }
    }
};
inline constexpr LiftedInsphereTable kLiftedInsphere{};

/// The lower / upper pattern of five lifted points (bit i: p[i] has z = 0).
inline unsigned lifted_pattern(const Point3* const p[5]) {
    unsigned m = 0;
    for (int i = 0; i < 5; ++i) m |= (p[i]->z == 0.0 ? 1u : 0u) << i;
    return m;
}

/// The filter above with the four points r1, r2, s1, r3 fixed and s2
/// free: their differences, minors and lifts are computed once, and each
/// sign() repeats only the terms of s2, every value rounded exactly as in
/// one whole evaluation. The slab builder compares many candidates s2
/// against one sphere this way (bg_tetra.cpp: a face and the same-plane
/// apex, the candidates on the other plane).
//
// box_err (optional): lifted_insphere_box_err of a box holding all five
// points; a determinant beyond it is certain without the permanent.
class LiftedSphereFilter {
public:
    LiftedSphereFilter() = default;
    /// r1, r2, s1, r3 as in the formula above; sign: kLiftedInsphere's.
    LiftedSphereFilter(const Point3& r1, const Point3& r2, const Point3& s1, const Point3& r3,
                       int sign, double box_err = std::numeric_limits<double>::infinity())
        : ox_(r3.x), oy_(r3.y), ax_(r1.x - ox_), ay_(r1.y - oy_), bx_(r2.x - ox_),
          by_(r2.y - oy_), box_err_(box_err), sign_(sign) {
        const double cx = s1.x - ox_, cy = s1.y - oy_;
        const double axby = ax_ * by_, bxay = bx_ * ay_;
        const double axcy = ax_ * cy, cxay = cx * ay_;
        const double bxcy = bx_ * cy, cxby = cx * by_;
        ab_ = axby - bxay;
        ac_ = axcy - cxay;
        bc_ = bxcy - cxby;
        la_ = ax_ * ax_ + ay_ * ay_;
        lb_ = bx_ * bx_ + by_ * by_;
        lc_ = cx * cx + cy * cy;
        lab_ = la_ + lb_;
        lalb2_ = 2.0 * (la_ * lb_);
    }
    /// The sign of insphere with s2 = d when certain (true), else false.
    bool sign(const Point3& d, Sign& out) const {
        const double dx = d.x - ox_, dy = d.y - oy_;
        const double axdy = ax_ * dy, dxay = dx * ay_;
        const double bxdy = bx_ * dy, dxby = dx * by_;
        const double ad = axdy - dxay, bd = bxdy - dxby;
        const double ld = dx * dx + dy * dy;
        const double det = ((ld - lc_) * ab_ + lb_ * (ac_ - ad)) + la_ * (bd - bc_);
        if (det > box_err_ || -det > box_err_) {
            out = (det > 0) == (sign_ > 0) ? Sign::Positive : Sign::Negative;
            return true;
        }
        const double permanent = lab_ * (lc_ + ld) + lalb2_;
        const double mass = 1.0 + 3.0 * (lab_ + (lc_ + ld));
        Sign s;
        if (!filter_sign(det, permanent, kLiftedInsphereBound, mass, s)) return false;
        out = sign_ > 0 ? s : negate(s);
        return true;
    }

private:
    double ox_ = 0, oy_ = 0, ax_ = 0, ay_ = 0, bx_ = 0, by_ = 0;
    double ab_ = 0, ac_ = 0, bc_ = 0, la_ = 0, lb_ = 0, lc_ = 0, lab_ = 0, lalb2_ = 0;
    double box_err_ = std::numeric_limits<double>::infinity();
    int sign_ = 0;
};

/// An error bound of the filter above valid for all points of box (as the
/// Delaunay kernel's BoxFilter): with d the larger rounded side, every
/// rounded difference is at most d, each rounded lift at most 2 d^2, so the
/// computed P' is at most (4 d^2)(4 d^2) + 2 (2 d^2)(2 d^2) = 24 d^4 and the
/// mass at most 1 + 3 (8 d^2), each rounded upwards as computed here.
/// Infinite (no use) when that is not finite or too small for the filter.
inline double lifted_insphere_box_err(const Box2& box) {
    if (box.empty()) return std::numeric_limits<double>::infinity();
    const double d = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
    const double d2 = d * d;
    const double p = 24.0 * (d2 * d2);
    const double mass = 1.0 + 3.0 * (8.0 * d2);
    if (!(std::isfinite(p) && p >= kMinPermanent && mass * kUnderflowMassScale <= p))
        return std::numeric_limits<double>::infinity();
    return kLiftedInsphereBound * p;
}

/// The filter of insphere(p[0], .., p[4]) on lifted points split 3 + 2
/// (the formula and bound above): stores the sign and returns true when it
/// is certain, false when the exact stage must decide.
/// box_err: as LiftedSphereFilter's.
inline bool lifted_insphere_filter(const Point3* const p[5], const LiftedInsphereCase& k,
                                   Sign& out,
                                   double box_err = std::numeric_limits<double>::infinity()) {
    const LiftedSphereFilter f(*p[k.pos[0]], *p[k.pos[1]], *p[k.pos[2]], *p[k.pos[4]], k.sign,
                               box_err);
    return f.sign(*p[k.pos[3]], out);
}

/// insphere_sos on lifted slab points (z = 0 or 1; lower_pattern must be
/// what lifted_pattern gives, bit i set iff argument i has z = 0 — the
/// builder knows it from the vertex ids, the tests check it): the same
/// sign on every input, with the filter above for 3 + 2 splits; whatever it
/// cannot decide (and other splits) goes to insphere_sos itself, so exact
/// values and the symbolic perturbation of ties are untouched.
/// box_err: lifted_insphere_box_err of a box holding the five (or infinity).
inline Sign lifted_insphere_sos(const Point3& a, const Point3& b, const Point3& c,
                                const Point3& d, const Point3& e, std::uint32_t ia,
                                std::uint32_t ib, std::uint32_t ic, std::uint32_t id,
                                std::uint32_t ie, unsigned lower_pattern,
                                PredicateCounters* counters,
                                double box_err = std::numeric_limits<double>::infinity()) {
    const Point3* const p[5] = {&a, &b, &c, &d, &e};
    const LiftedInsphereCase& k = kLiftedInsphere.entry[lower_pattern & 31u];
    Sign s;
    if (k.sign != 0 && lifted_insphere_filter(p, k, s, box_err)) {
        if (counters) ++counters->insphere_calls;
        return s;
    }
    return insphere_sos(a, b, c, d, e, ia, ib, ic, id, ie, counters);
}

}  // namespace cmbg::detail
