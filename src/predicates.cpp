// predicates.cpp — the exact stage of the predicates in predicates.hpp, and
// the symbolically perturbed variants.
//
// Exact arithmetic uses floating-point expansions: a number is held as a sum
// of doubles c[0] + c[1] + ... + c[n-1], nonoverlapping and sorted by
// increasing magnitude, with zero components removed (a zero expansion is the
// single component 0.0). The sign of an expansion is the sign of its last
// (largest) component. The error-free transformations below (two_sum,
// two_product by Dekker's splitting) rely on IEEE-754 double arithmetic with
// round-to-nearest-even and no fused multiply-add contraction; the Makefile
// compiles with -ffp-contract=off for that reason.
//
// Before evaluating, the inputs of one call are rescaled by a power of two
// so that the largest coordinate magnitude lies in [2^K, 2^(K+1)), K chosen
// per predicate (kTargetExponent* below): this is exact, preserves the sign
// of every determinant (each is homogeneous in the coordinates), keeps all
// values below overflow, and lifts the smallest components as far above the
// underflow threshold as overflow allows.
//
// Why that makes the result exact. Write every coordinate of the call, after
// rescaling, as an integer multiple of g (g the lowest set bit over all of
// them). Every component of a degree-i intermediate expansion is a nonzero
// multiple of g^i, so every error term that two_sum and Dekker's two_product
// produce is a multiple of g^d (d the degree of the determinant) and is
// representable as long as g^d >= 2^-1074. With the largest coordinate at
// 2^K that holds while the coordinates, as integers times one power of two,
// need at most K + 1074/d bits (see kExactBits* in predicates.hpp); wider
// calls go to the big-integer evaluation in predicates_wide.cpp.
#include "cmbg/predicates.hpp"

#include "predicates_wide.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

namespace cmbg {
namespace {

/// 2^27 + 1: splits a double into two 26-bit halves (Dekker).
constexpr double kSplitter = 134217729.0;

inline void two_sum(double a, double b, double& x, double& y) {
    x = a + b;
    const double bv = x - a;
    const double av = x - bv;
    y = (a - av) + (b - bv);
}

inline void fast_two_sum(double a, double b, double& x, double& y) {  // needs |a| >= |b|
    x = a + b;
    y = b - (x - a);
}

inline void two_diff(double a, double b, double& x, double& y) {
    x = a - b;
    const double bv = a - x;
    const double av = x + bv;
    y = (a - av) + (bv - b);
}

inline void split(double a, double& hi, double& lo) {
    const double c = kSplitter * a;
    hi = c - (c - a);
    lo = a - hi;
}

/// x + y = a * b exactly, b already split into bhi + blo.
inline void two_product_presplit(double a, double b, double bhi, double blo, double& x,
                                 double& y) {
    x = a * b;
    double ahi, alo;
    split(a, ahi, alo);
    const double err = ((x - ahi * bhi) - alo * bhi) - ahi * blo;
    y = alo * blo - err;
}

/// Stores a - b exactly as an expansion of at most 2 components; returns n.
int exp_diff(double a, double b, double* h) {
    double x, y;
    two_diff(a, b, x, y);
    if (y == 0.0) {
        h[0] = x;
        return 1;
    }
    h[0] = y;
    h[1] = x;
    return 2;
}

/// h = e + f (at most en + fn components). h must not alias e or f.
int exp_sum(const double* e, int en, const double* f, int fn, double* h) {
    int i = 0, j = 0, k = 0;
    // Components are consumed in order of increasing magnitude.
    auto next = [&]() -> double {
        if (j >= fn || (i < en && std::fabs(e[i]) <= std::fabs(f[j]))) return e[i++];
        return f[j++];
    };
    double q = next();
    while (i < en || j < fn) {
        double qn, hh;
        two_sum(q, next(), qn, hh);
        q = qn;
        if (hh != 0.0) h[k++] = hh;
    }
    if (q != 0.0 || k == 0) h[k++] = q;
    return k;
}

/// h = e * b (at most 2 en components). h must not alias e.
int exp_scale(const double* e, int en, double b, double* h) {
    double bhi, blo;
    split(b, bhi, blo);
    int k = 0;
    double q, hh;
    two_product_presplit(e[0], b, bhi, blo, q, hh);
    if (hh != 0.0) h[k++] = hh;
    for (int i = 1; i < en; ++i) {
        double p1, p0, s;
        two_product_presplit(e[i], b, bhi, blo, p1, p0);
        two_sum(q, p0, s, hh);
        if (hh != 0.0) h[k++] = hh;
        fast_two_sum(p1, s, q, hh);
        if (hh != 0.0) h[k++] = hh;
    }
    if (q != 0.0 || k == 0) h[k++] = q;
    return k;
}

void exp_negate(double* e, int en) {
    for (int i = 0; i < en; ++i) e[i] = -e[i];
}

Sign exp_sign(const double* e, int en) {
    const double top = e[en - 1];
    return top > 0.0 ? Sign::Positive : (top < 0.0 ? Sign::Negative : Sign::Zero);
}

/// A fixed-capacity expansion for the small predicates (kept on the stack).
template <int N>
struct Exp {
    double c[N];
    int n = 0;
};

template <int A, int B>
Exp<2 * A * B> mul(const Exp<A>& e, const Exp<B>& f) {
    Exp<2 * A * B> out;
    double scaled[2 * A];
    double tmp[2 * A * B];
    out.n = exp_scale(e.c, e.n, f.c[0], out.c);
    for (int j = 1; j < f.n; ++j) {
        const int sn = exp_scale(e.c, e.n, f.c[j], scaled);
        const int tn = exp_sum(out.c, out.n, scaled, sn, tmp);
        std::copy(tmp, tmp + tn, out.c);
        out.n = tn;
    }
    return out;
}

template <int A, int B>
Exp<A + B> add(const Exp<A>& e, const Exp<B>& f) {
    Exp<A + B> out;
    out.n = exp_sum(e.c, e.n, f.c, f.n, out.c);
    return out;
}

template <int A, int B>
Exp<A + B> sub(const Exp<A>& e, Exp<B> f) {
    exp_negate(f.c, f.n);
    return add(e, f);
}

Exp<2> diff(double a, double b) {
    Exp<2> out;
    out.n = exp_diff(a, b, out.c);
    return out;
}

// Target exponents K of the rescaling, one per predicate. The bound on the
// largest intermediate value is |det| < 2^(d*K + 17) (coordinates below
// 2^(K+1), differences below 2^(K+2), sums of at most 6 products); it must
// stay below 2^1023, and the operands of split() (degree <= 3) below 2^996.
constexpr int kTargetExponentOrient2d = 450;  // |det| < 2^917
constexpr int kTargetExponentIncircle = 230;  // |det| < 2^937, split operands < 2^466
constexpr int kTargetExponentOrient3d = 300;  // |det| < 2^917, split operands < 2^606
constexpr int kTargetExponentInsphere = 180;  // |det| < 2^917, split operands < 2^550
static_assert(kTargetExponentOrient2d + 1074 / 2 == detail::kExactBitsOrient2d, "");
static_assert(kTargetExponentIncircle + 1074 / 4 == detail::kExactBitsIncircle, "");
static_assert(kTargetExponentOrient3d + 1074 / 3 == detail::kExactBitsOrient3d, "");
static_assert(kTargetExponentInsphere + 1074 / 5 == detail::kExactBitsInsphere, "");

/// Power-of-two exponent that brings max_abs into [2^target, 2^(target+1)).
int rescale_exponent(double max_abs, int target) { return target - std::ilogb(max_abs); }

double max_abs2(std::initializer_list<Point2> pts) {
    double m = 0.0;
    for (const Point2& p : pts) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
    return m;
}

double max_abs3(std::initializer_list<Point3> pts) {
    double m = 0.0;
    for (const Point3& p : pts) m = std::max({m, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    return m;
}

/// x * 2^s, as std::ldexp(x, s) gives it: a product with the power of two
/// when that is a normal double (the same correctly rounded value, without
/// the library call: 12 of them per orient3d were a fifth of its exact stage).
struct PowerOfTwo {
    double factor = 0.0;  ///< 2^s, or 0 when 2^s is not a normal double
    int s = 0;
    explicit PowerOfTwo(int e) : s(e) {
        if (e >= -1022 && e <= 1023) {
            const std::uint64_t bits = static_cast<std::uint64_t>(e + 1023) << 52;
            std::memcpy(&factor, &bits, sizeof factor);
        }
    }
    double operator()(double x) const { return factor != 0.0 ? x * factor : std::ldexp(x, s); }
};

Point2 scaled(Point2 p, int s) {
    const PowerOfTwo f(s);
    return {f(p.x), f(p.y)};
}
Point3 scaled(const Point3& p, int s) {
    const PowerOfTwo f(s);
    return {f(p.x), f(p.y), f(p.z)};
}

/// Exact 2x2 minor  px*qy - qx*py  of expansions.
Exp<16> minor2(const Exp<2>& px, const Exp<2>& py, const Exp<2>& qx, const Exp<2>& qy) {
    return sub(mul(px, qy), mul(qx, py));
}

Exp<16> lift2(const Exp<2>& x, const Exp<2>& y) { return add(mul(x, x), mul(y, y)); }

// ---- the exact-difference path ----------------------------------------
//
// Every determinant here is one of the differences of the points to the
// last one. When each difference is an exact double (Sterbenz's lemma
// makes that the rule for nearby points: a - b is exact when b/2 <= a <=
// 2b) the determinant of the differences themselves is the exact value,
// and its expansions start from one component instead of two: no
// rescaling, no width check, a quarter of the components. That needs the
// arithmetic to stay exact without the rescaling: a difference is zero or
// of magnitude in [2^-L, 2^L] with L = 1074 / degree - 52 rounded down to a
// round number, so every error term of a product of `degree` differences
// is a multiple of 2^-1074 or more (each difference is a multiple of
// 2^-(L+52)), and every value stays far below overflow and below split()'s
// limit. Otherwise the general path decides (rescaled, two-component
// differences).

/// Magnitude limits [lo, hi] = [2^-L, 2^L] of the exact-difference path
/// for one degree (see above).
struct DifferenceRange {
    double lo, hi;
};
constexpr DifferenceRange kDifferences2{0x1p-450, 0x1p450};  // orient2d
constexpr DifferenceRange kDifferences3{0x1p-300, 0x1p300};  // orient3d
constexpr DifferenceRange kDifferences4{0x1p-200, 0x1p200};  // incircle

/// out[i] = a[i] - b[i] for i < n, and whether every difference is exact and
/// zero or of magnitude within range.
bool exact_differences(const double* a, const double* b, int n, DifferenceRange range, double* out) {
    const double hi = range.hi, lo = range.lo;
    for (int i = 0; i < n; ++i) {
        double x, y;
        two_diff(a[i], b[i], x, y);
        const double m = std::fabs(x);
        if (y != 0.0 || m > hi || (m < lo && x != 0.0) || std::isnan(x)) return false;
        out[i] = x;
    }
    return true;
}

/// x + y = a * b exactly (Dekker's product).
inline void two_product(double a, double b, double& x, double& y) {
    double bhi, blo;
    split(b, bhi, blo);
    two_product_presplit(a, b, bhi, blo, x, y);
}

/// a * b - c * d of doubles, exactly (at most 4 components).
Exp<4> product_difference(double a, double b, double c, double d) {
    double e[2], f[2];
    two_product(a, b, e[1], e[0]);
    two_product(c, d, f[1], f[0]);
    f[0] = -f[0];
    f[1] = -f[1];
    Exp<4> out;
    out.n = exp_sum(e, 2, f, 2, out.c);
    return out;
}

/// e * b for one double b (at most 2 N components).
template <int N>
Exp<2 * N> scale(const Exp<N>& e, double b) {
    Exp<2 * N> out;
    out.n = exp_scale(e.c, e.n, b, out.c);
    return out;
}

}  // namespace

namespace detail {

Sign orient2d_exact(Point2 a, Point2 b, Point2 c) {
    {
        const double p[4] = {a.x, a.y, b.x, b.y}, q[4] = {c.x, c.y, c.x, c.y};
        double d[4];
        if (exact_differences(p, q, 4, kDifferences2, d)) {
            const Exp<4> det = product_difference(d[0], d[3], d[2], d[1]);
            return exp_sign(det.c, det.n);
        }
    }
    const double v[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
    if (coordinate_bits(v, 6) > kExactBitsOrient2d) return orient2d_wide(v);
    const double m = max_abs2({a, b, c});
    if (m == 0.0) return Sign::Zero;
    const int s = rescale_exponent(m, kTargetExponentOrient2d);
    a = scaled(a, s), b = scaled(b, s), c = scaled(c, s);
    const Exp<16> det = minor2(diff(a.x, c.x), diff(a.y, c.y), diff(b.x, c.x), diff(b.y, c.y));
    return exp_sign(det.c, det.n);
}

Sign incircle_exact(Point2 a, Point2 b, Point2 c, Point2 d) {
    {
        const double p[6] = {a.x, a.y, b.x, b.y, c.x, c.y}, q[6] = {d.x, d.y, d.x, d.y, d.x, d.y};
        double e[6];
        if (exact_differences(p, q, 6, kDifferences4, e)) {
            const double ax = e[0], ay = e[1], bx = e[2], by = e[3], cx = e[4], cy = e[5];
            auto lift = [](double x, double y) { return product_difference(x, x, -y, y); };  // x^2 + y^2
            const Exp<32> ta = mul(lift(ax, ay), product_difference(bx, cy, cx, by));
            const Exp<32> tb = mul(lift(bx, by), product_difference(cx, ay, ax, cy));
            const Exp<32> tc = mul(lift(cx, cy), product_difference(ax, by, bx, ay));
            const Exp<96> det = add(add(ta, tb), tc);
            return exp_sign(det.c, det.n);
        }
    }
    const double v[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
    if (coordinate_bits(v, 8) > kExactBitsIncircle) return incircle_wide(v);
    const double m = max_abs2({a, b, c, d});
    if (m == 0.0) return Sign::Zero;
    const int s = rescale_exponent(m, kTargetExponentIncircle);
    a = scaled(a, s), b = scaled(b, s), c = scaled(c, s), d = scaled(d, s);
    const Exp<2> ax = diff(a.x, d.x), ay = diff(a.y, d.y);
    const Exp<2> bx = diff(b.x, d.x), by = diff(b.y, d.y);
    const Exp<2> cx = diff(c.x, d.x), cy = diff(c.y, d.y);
    const Exp<512> ta = mul(lift2(ax, ay), minor2(bx, by, cx, cy));
    const Exp<512> tb = mul(lift2(bx, by), minor2(cx, cy, ax, ay));
    const Exp<512> tc = mul(lift2(cx, cy), minor2(ax, ay, bx, by));
    const Exp<1536> det = add(add(ta, tb), tc);
    return exp_sign(det.c, det.n);
}

Sign orient3d_exact(const Point3& a0, const Point3& b0, const Point3& c0, const Point3& d0) {
    {
        const double p[9] = {a0.x, a0.y, a0.z, b0.x, b0.y, b0.z, c0.x, c0.y, c0.z};
        const double q[9] = {d0.x, d0.y, d0.z, d0.x, d0.y, d0.z, d0.x, d0.y, d0.z};
        double e[9];
        if (exact_differences(p, q, 9, kDifferences3, e)) {
            const double ax = e[0], ay = e[1], az = e[2], bx = e[3], by = e[4], bz = e[5];
            const double cx = e[6], cy = e[7], cz = e[8];
            const Exp<8> ta = scale(product_difference(bx, cy, cx, by), az);
            const Exp<8> tb = scale(product_difference(cx, ay, ax, cy), bz);
            const Exp<8> tc = scale(product_difference(ax, by, bx, ay), cz);
            const Exp<24> det = add(add(ta, tb), tc);
            return exp_sign(det.c, det.n);
        }
    }
    const double v[12] = {a0.x, a0.y, a0.z, b0.x, b0.y, b0.z, c0.x, c0.y, c0.z, d0.x, d0.y, d0.z};
    if (coordinate_bits(v, 12) > kExactBitsOrient3d) return orient3d_wide(v);
    const double m = max_abs3({a0, b0, c0, d0});
    if (m == 0.0) return Sign::Zero;
    const int s = rescale_exponent(m, kTargetExponentOrient3d);
    const Point3 a = scaled(a0, s), b = scaled(b0, s), c = scaled(c0, s), d = scaled(d0, s);
    const Exp<2> ax = diff(a.x, d.x), ay = diff(a.y, d.y), az = diff(a.z, d.z);
    const Exp<2> bx = diff(b.x, d.x), by = diff(b.y, d.y), bz = diff(b.z, d.z);
    const Exp<2> cx = diff(c.x, d.x), cy = diff(c.y, d.y), cz = diff(c.z, d.z);
    const Exp<64> ta = mul(minor2(bx, by, cx, cy), az);
    const Exp<64> tb = mul(minor2(cx, cy, ax, ay), bz);
    const Exp<64> tc = mul(minor2(ax, ay, bx, by), cz);
    const Exp<192> det = add(add(ta, tb), tc);
    return exp_sign(det.c, det.n);
}

namespace {

/// A heap expansion for insphere, whose worst-case sizes (tens of thousands
/// of components) do not belong on a thread's stack.
struct HeapExp {
    std::unique_ptr<double[]> c;
    int n = 0;
};

HeapExp heap_mul(const double* e, int en, const double* f, int fn) {
    HeapExp out;
    out.c.reset(new double[static_cast<std::size_t>(2) * en * fn]);
    std::unique_ptr<double[]> scaled_e(new double[static_cast<std::size_t>(2) * en]);
    std::unique_ptr<double[]> tmp(new double[static_cast<std::size_t>(2) * en * fn]);
    out.n = exp_scale(e, en, f[0], out.c.get());
    for (int j = 1; j < fn; ++j) {
        const int sn = exp_scale(e, en, f[j], scaled_e.get());
        const int tn = exp_sum(out.c.get(), out.n, scaled_e.get(), sn, tmp.get());
        std::copy(tmp.get(), tmp.get() + tn, out.c.get());
        out.n = tn;
    }
    return out;
}

HeapExp heap_add(const HeapExp& e, const HeapExp& f) {
    HeapExp out;
    out.c.reset(new double[static_cast<std::size_t>(e.n) + f.n]);
    out.n = exp_sum(e.c.get(), e.n, f.c.get(), f.n, out.c.get());
    return out;
}

/// 3x3 determinant  pz*qr - qz*pr + rz*pq  from the 2x2 minors.
Exp<192> minor3(const Exp<2>& pz, const Exp<16>& qr, const Exp<2>& qz, const Exp<16>& pr,
                const Exp<2>& rz, const Exp<16>& pq) {
    return add(sub(mul(qr, pz), mul(pr, qz)), mul(pq, rz));
}

}  // namespace

Sign insphere_exact(const Point3& a0, const Point3& b0, const Point3& c0, const Point3& d0,
                    const Point3& e0) {
    const double v[15] = {a0.x, a0.y, a0.z, b0.x, b0.y, b0.z, c0.x, c0.y, c0.z,
                          d0.x, d0.y, d0.z, e0.x, e0.y, e0.z};
    if (coordinate_bits(v, 15) > kExactBitsInsphere) return insphere_wide(v);
    const double m = max_abs3({a0, b0, c0, d0, e0});
    if (m == 0.0) return Sign::Zero;
    const int s = rescale_exponent(m, kTargetExponentInsphere);
    const Point3 a = scaled(a0, s), b = scaled(b0, s), c = scaled(c0, s), d = scaled(d0, s),
                 e = scaled(e0, s);
    const Exp<2> ax = diff(a.x, e.x), ay = diff(a.y, e.y), az = diff(a.z, e.z);
    const Exp<2> bx = diff(b.x, e.x), by = diff(b.y, e.y), bz = diff(b.z, e.z);
    const Exp<2> cx = diff(c.x, e.x), cy = diff(c.y, e.y), cz = diff(c.z, e.z);
    const Exp<2> dx = diff(d.x, e.x), dy = diff(d.y, e.y), dz = diff(d.z, e.z);
    const Exp<16> ab = minor2(ax, ay, bx, by), bc = minor2(bx, by, cx, cy);
    const Exp<16> cd = minor2(cx, cy, dx, dy), da = minor2(dx, dy, ax, ay);
    const Exp<16> ac = minor2(ax, ay, cx, cy), bd = minor2(bx, by, dx, dy);
    // abc = az*bc - bz*ac + cz*ab, and cyclically (see predicates.hpp).
    const Exp<192> abc = minor3(az, bc, bz, ac, cz, ab);
    const Exp<192> bcd = minor3(bz, cd, cz, bd, dz, bc);
    Exp<16> neg_ac = ac, neg_bd = bd;
    exp_negate(neg_ac.c, neg_ac.n);
    exp_negate(neg_bd.c, neg_bd.n);
    const Exp<192> cda = minor3(cz, da, dz, neg_ac, az, cd);  // cz*da + dz*ac + az*cd
    const Exp<192> dab = minor3(dz, ab, az, neg_bd, bz, da);  // dz*ab + az*bd + bz*da
    auto lift3 = [](const Exp<2>& x, const Exp<2>& y, const Exp<2>& z) {
        return add(add(mul(x, x), mul(y, y)), mul(z, z));
    };
    Exp<24> la = lift3(ax, ay, az), lb = lift3(bx, by, bz);
    const Exp<24> lc = lift3(cx, cy, cz), ld = lift3(dx, dy, dz);
    // det = (ld*abc - lc*dab) + (lb*cda - la*bcd)
    Exp<24> neg_lc = lc;
    exp_negate(neg_lc.c, neg_lc.n);
    exp_negate(la.c, la.n);
    const HeapExp t1 = heap_mul(abc.c, abc.n, ld.c, ld.n);
    const HeapExp t2 = heap_mul(dab.c, dab.n, neg_lc.c, neg_lc.n);
    const HeapExp t3 = heap_mul(cda.c, cda.n, lb.c, lb.n);
    const HeapExp t4 = heap_mul(bcd.c, bcd.n, la.c, la.n);
    const HeapExp det = heap_add(heap_add(t1, t2), heap_add(t3, t4));
    return exp_sign(det.c.get(), det.n);
}

}  // namespace detail

namespace {

/// Decides an exact tie: the candidate cofactors, one per argument, are
/// examined from the highest index down; the first nonzero one decides.
template <int K, class Cofactor>
Sign decide_by_index(const std::uint32_t (&idx)[K], Cofactor cofactor) {
    int order[K];
    for (int i = 0; i < K; ++i) order[i] = i;
    std::sort(order, order + K, [&](int l, int r) { return idx[l] > idx[r]; });
    for (int k = 0; k < K; ++k) {
        const Sign s = cofactor(order[k]);
        if (s != Sign::Zero) return s;
    }
    return Sign::Zero;
}

}  // namespace

Sign dot2d(Point2 a, Point2 b, Point2 c, PredicateCounters* counters) {
    // Same evaluation shape as orient2d (two products of differences, one
    // sum), hence the same forward error bound and underflow mass. Counted
    // as an orient2d call.
    const double l = (a.x - c.x) * (b.x - c.x);
    const double r = (a.y - c.y) * (b.y - c.y);
    if (counters) ++counters->orient2d_calls;
    Sign s;
    if (detail::filter_sign(l + r, std::fabs(l) + std::fabs(r), detail::kOrient2dBound, 1.0, s))
        return s;
    if (counters) ++counters->orient2d_exact;
    const double v[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
    if (detail::coordinate_bits(v, 6) > detail::kExactBitsOrient2d) return detail::dot2d_wide(v);
    const double m = max_abs2({a, b, c});
    if (m == 0.0) return Sign::Zero;
    const int k = rescale_exponent(m, kTargetExponentOrient2d);
    a = scaled(a, k), b = scaled(b, k), c = scaled(c, k);
    const Exp<16> det = add(mul(diff(a.x, c.x), diff(b.x, c.x)), mul(diff(a.y, c.y), diff(b.y, c.y)));
    return exp_sign(det.c, det.n);
}

Sign incircle_sos(Point2 a, Point2 b, Point2 c, Point2 d, std::uint32_t ia, std::uint32_t ib,
                  std::uint32_t ic, std::uint32_t id, PredicateCounters* counters) {
    const Sign s = incircle(a, b, c, d, counters);
    if (s != Sign::Zero) return s;
    return incircle_tiebreak(a, b, c, d, ia, ib, ic, id, counters);
}

Sign incircle_tiebreak(Point2 a, Point2 b, Point2 c, Point2 d, std::uint32_t ia, std::uint32_t ib,
                       std::uint32_t ic, std::uint32_t id, PredicateCounters* counters) {
    // d/d(lift of point k) of the 4x4 determinant with rows (x, y, x^2+y^2, 1):
    // the signed minor of the other three points.
    const std::uint32_t idx[4] = {ia, ib, ic, id};
    return decide_by_index<4>(idx, [&](int k) {
        switch (k) {
            case 0: return orient2d(b, c, d, counters);
            case 1: return negate(orient2d(a, c, d, counters));
            case 2: return orient2d(a, b, d, counters);
            default: return negate(orient2d(a, b, c, counters));
        }
    });
}

Sign insphere_sos(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                  const Point3& e, std::uint32_t ia, std::uint32_t ib, std::uint32_t ic,
                  std::uint32_t id, std::uint32_t ie, PredicateCounters* counters) {
    const Sign s = insphere(a, b, c, d, e, counters);
    if (s != Sign::Zero) return s;
    // Rows (x, y, z, x^2+y^2+z^2, 1): cofactor signs alternate -, +, -, +, -.
    const std::uint32_t idx[5] = {ia, ib, ic, id, ie};
    return decide_by_index<5>(idx, [&](int k) {
        switch (k) {
            case 0: return negate(orient3d(b, c, d, e, counters));
            case 1: return orient3d(a, c, d, e, counters);
            case 2: return negate(orient3d(a, b, d, e, counters));
            case 3: return orient3d(a, b, c, e, counters);
            default: return negate(orient3d(a, b, c, d, counters));
        }
    });
}

}  // namespace cmbg
