// test_predicates.cpp — the four exact predicates and their symbolically
// perturbed variants against an independent exact reference.
//
// The reference (namespace ref below) shares no code with the library: every
// double is split into an odd integer times a power of two, all coordinates
// of one call are brought to one common power of two (a positive factor, so
// signs are unchanged), and the textbook homogeneous determinants
//   orient2d  rows (x, y, 1)                 3x3
//   incircle  rows (x, y, x^2+y^2, 1)        4x4
//   orient3d  rows (x, y, z, 1)              4x4
//   insphere  rows (x, y, z, x^2+y^2+z^2, 1) 5x5
// are expanded (Laplace, minors memoised by row subset) in a small signed
// big-integer type. The inputs are near-degenerate by construction (points
// on a line / circle / plane / sphere rounded and moved by a few ulps, exact
// lattice configurations, tiny offsets on huge coordinates), so that a
// naive double evaluation is often wrong; the tests check that it is.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "cmbg/predicates.hpp"
#include "test_rng.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define CMBG_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CMBG_TEST_SANITIZED 1
#endif
#endif

namespace {

using cmbg::Point2;
using cmbg::Point3;
using cmbg::PredicateCounters;
using cmbg::Sign;
using cmbg::to_int;

#if defined(CMBG_TEST_SANITIZED)
/// Random cases per predicate: fewer under the (10x slower) sanitizers.
constexpr int kCases = 10000;
/// Cases per predicate for the more expensive property tests.
constexpr int kPropertyCases = 200;
#else
constexpr int kCases = 100000;
constexpr int kPropertyCases = 1500;
#endif

// ---------------------------------------------------------------------------
// Exact reference: signed big integers and determinants.
// ---------------------------------------------------------------------------
namespace ref {

/// Signed magnitude big integer, 32-bit limbs, little-endian, no leading
/// zero limb (n == 0 is zero). The capacity covers a degree-5 determinant of
/// arbitrary finite doubles (5 * 2100 bits plus carries).
struct Big {
    static constexpr int kLimbs = 360;
    std::uint32_t d[kLimbs];
    int n = 0;
    bool neg = false;

    Big() = default;
    Big(const Big& o) : n(o.n), neg(o.neg) { std::copy(o.d, o.d + o.n, d); }
    Big& operator=(const Big& o) {
        n = o.n;
        neg = o.neg;
        std::copy(o.d, o.d + o.n, d);
        return *this;
    }
};

[[noreturn]] void overflow() {
    std::fprintf(stderr, "test_predicates: reference big integer overflow\n");
    std::abort();
}

void trim(Big& a) {
    while (a.n > 0 && a.d[a.n - 1] == 0) --a.n;
    if (a.n == 0) a.neg = false;
}

Big from_u64(std::uint64_t v, bool negative = false) {
    Big r;
    r.d[0] = static_cast<std::uint32_t>(v);
    r.d[1] = static_cast<std::uint32_t>(v >> 32);
    r.n = 2;
    r.neg = negative;
    trim(r);
    return r;
}

Big from_i64(std::int64_t v) {
    const std::uint64_t mag = v < 0 ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
    return from_u64(mag, v < 0);
}

/// 2^k, k >= 0.
Big pow2(int k) {
    Big r;
    const int word = k / 32;
    if (word + 1 > Big::kLimbs) overflow();
    std::fill(r.d, r.d + word + 1, 0u);
    r.d[word] = 1u << (k % 32);
    r.n = word + 1;
    return r;
}

int cmp_mag(const Big& a, const Big& b) {
    if (a.n != b.n) return a.n < b.n ? -1 : 1;
    for (int i = a.n - 1; i >= 0; --i)
        if (a.d[i] != b.d[i]) return a.d[i] < b.d[i] ? -1 : 1;
    return 0;
}

/// |a| + |b|.
Big add_mag(const Big& a, const Big& b) {
    Big r;
    const int n = std::max(a.n, b.n);
    if (n + 1 > Big::kLimbs) overflow();
    std::uint64_t carry = 0;
    for (int i = 0; i < n; ++i) {
        const std::uint64_t t = carry + (i < a.n ? a.d[i] : 0u) + (i < b.n ? b.d[i] : 0u);
        r.d[i] = static_cast<std::uint32_t>(t);
        carry = t >> 32;
    }
    r.d[n] = static_cast<std::uint32_t>(carry);
    r.n = n + 1;
    trim(r);
    return r;
}

/// |a| - |b|, requires |a| >= |b|.
Big sub_mag(const Big& a, const Big& b) {
    Big r;
    std::int64_t borrow = 0;
    for (int i = 0; i < a.n; ++i) {
        std::int64_t t = static_cast<std::int64_t>(a.d[i]) - (i < b.n ? b.d[i] : 0u) - borrow;
        borrow = t < 0 ? 1 : 0;
        if (t < 0) t += std::int64_t{1} << 32;
        r.d[i] = static_cast<std::uint32_t>(t);
    }
    r.n = a.n;
    trim(r);
    return r;
}

Big add(const Big& a, const Big& b) {
    Big r;
    if (a.neg == b.neg) {
        r = add_mag(a, b);
        r.neg = a.neg;
    } else if (cmp_mag(a, b) >= 0) {
        r = sub_mag(a, b);
        r.neg = a.neg;
    } else {
        r = sub_mag(b, a);
        r.neg = b.neg;
    }
    trim(r);
    return r;
}

Big negated(Big a) {
    if (a.n != 0) a.neg = !a.neg;
    return a;
}

Big mul(const Big& a, const Big& b) {
    Big r;
    if (a.n == 0 || b.n == 0) return r;
    const int n = a.n + b.n;
    if (n > Big::kLimbs) overflow();
    std::fill(r.d, r.d + n, 0u);
    for (int i = 0; i < a.n; ++i) {
        std::uint64_t carry = 0;
        for (int j = 0; j < b.n; ++j) {
            const std::uint64_t t =
                static_cast<std::uint64_t>(a.d[i]) * b.d[j] + r.d[i + j] + carry;
            r.d[i + j] = static_cast<std::uint32_t>(t);
            carry = t >> 32;
        }
        r.d[i + b.n] = static_cast<std::uint32_t>(carry);
    }
    r.n = n;
    r.neg = a.neg != b.neg;
    trim(r);
    return r;
}

int sign(const Big& a) { return a.n == 0 ? 0 : (a.neg ? -1 : 1); }

/// Sign of the determinant of the n x n matrix m (row-major, n <= 5):
/// Laplace expansion along the columns from left to right, with the minor
/// of every row subset on the first k columns memoised.
int det_sign(const Big* m, int n) {
    Big minor[1 << 5];
    for (int r = 0; r < n; ++r) minor[1 << r] = m[r * n];
    for (int k = 2; k <= n; ++k) {
        for (int mask = 0; mask < (1 << n); ++mask) {
            if (__builtin_popcount(static_cast<unsigned>(mask)) != k) continue;
            Big acc;
            int pos = 0;
            for (int r = 0; r < n; ++r) {
                if (!(mask & (1 << r))) continue;
                const Big t = mul(m[r * n + k - 1], minor[mask ^ (1 << r)]);
                acc = add(acc, (pos + k - 1) % 2 ? negated(t) : t);
                ++pos;
            }
            minor[mask] = acc;
        }
    }
    return sign(minor[(1 << n) - 1]);
}

/// The coordinates of one call as integers: every double is an odd integer
/// times 2^e; all are multiplied by 2^-E, E the smallest such e.
template <std::size_t K>
std::array<Big, K> integerize(const std::array<double, K>& v) {
    std::uint64_t mant[K];
    int expo[K];
    int lowest = std::numeric_limits<int>::max();
    for (std::size_t i = 0; i < K; ++i) {
        mant[i] = 0;
        expo[i] = 0;
        if (v[i] == 0.0) continue;
        int e = 0;
        const double f = std::frexp(std::fabs(v[i]), &e);  // f in [0.5, 1)
        std::uint64_t m = static_cast<std::uint64_t>(std::ldexp(f, 53));
        e -= 53;
        while ((m & 1u) == 0) {
            m >>= 1;
            ++e;
        }
        mant[i] = m;
        expo[i] = e;
        lowest = std::min(lowest, e);
    }
    std::array<Big, K> out;
    for (std::size_t i = 0; i < K; ++i)
        out[i] = mant[i] == 0 ? Big{} : mul(from_u64(mant[i], v[i] < 0), pow2(expo[i] - lowest));
    return out;
}

Big sq(const Big& a) { return mul(a, a); }

int orient2d(Point2 a, Point2 b, Point2 c) {
    const auto X = integerize<6>({a.x, a.y, b.x, b.y, c.x, c.y});
    const Big one = from_u64(1);
    const Big m[9] = {X[0], X[1], one, X[2], X[3], one, X[4], X[5], one};
    return det_sign(m, 3);
}

int incircle(Point2 a, Point2 b, Point2 c, Point2 d) {
    const auto X = integerize<8>({a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y});
    const Big one = from_u64(1);
    Big m[16];
    for (int r = 0; r < 4; ++r) {
        m[r * 4 + 0] = X[2 * r];
        m[r * 4 + 1] = X[2 * r + 1];
        m[r * 4 + 2] = add(sq(X[2 * r]), sq(X[2 * r + 1]));
        m[r * 4 + 3] = one;
    }
    return det_sign(m, 4);
}

int orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    const auto X = integerize<12>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z});
    const Big one = from_u64(1);
    Big m[16];
    for (int r = 0; r < 4; ++r) {
        for (int k = 0; k < 3; ++k) m[r * 4 + k] = X[3 * r + k];
        m[r * 4 + 3] = one;
    }
    return det_sign(m, 4);
}

int insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
             const Point3& e) {
    const auto X = integerize<15>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z,
                                   e.x, e.y, e.z});
    const Big one = from_u64(1);
    Big m[25];
    for (int r = 0; r < 5; ++r) {
        for (int k = 0; k < 3; ++k) m[r * 5 + k] = X[3 * r + k];
        m[r * 5 + 3] = add(add(sq(X[3 * r]), sq(X[3 * r + 1])), sq(X[3 * r + 2]));
        m[r * 5 + 4] = one;
    }
    return det_sign(m, 5);
}

/// Bits between consecutive perturbation weights in the SoS references: more
/// than any cofactor of the small integer inputs used there (< 2^40).
constexpr int kWeightBits = 64;

/// Rank of idx[i] among idx[0..k) (0 = smallest).
int rank_of(const std::uint32_t* idx, int k, int i) {
    int r = 0;
    for (int j = 0; j < k; ++j) r += idx[j] < idx[i] ? 1 : 0;
    return r;
}

/// incircle of integer points whose lifted coordinates are raised by actual
/// weights 2^(kWeightBits * rank) / 2^M, M large: a literal instance of the
/// perturbation that incircle_sos simulates (point of higher index, much
/// larger weight), evaluated as one determinant.
int incircle_weighted(const std::array<std::array<std::int64_t, 2>, 4>& p,
                      const std::uint32_t (&idx)[4]) {
    const int kScale = kWeightBits * 5;  // 2^M: above every weight times cofactor
    const Big one = from_u64(1);
    Big m[16];
    for (int r = 0; r < 4; ++r) {
        const Big x = from_i64(p[r][0]), y = from_i64(p[r][1]);
        m[r * 4 + 0] = x;
        m[r * 4 + 1] = y;
        m[r * 4 + 2] = add(mul(add(sq(x), sq(y)), pow2(kScale)),
                           pow2(kWeightBits * rank_of(idx, 4, r)));
        m[r * 4 + 3] = one;
    }
    return det_sign(m, 4);
}

/// insphere counterpart of incircle_weighted.
int insphere_weighted(const std::array<std::array<std::int64_t, 3>, 5>& p,
                      const std::uint32_t (&idx)[5]) {
    const int kScale = kWeightBits * 6;
    const Big one = from_u64(1);
    Big m[25];
    for (int r = 0; r < 5; ++r) {
        const Big x = from_i64(p[r][0]), y = from_i64(p[r][1]), z = from_i64(p[r][2]);
        m[r * 5 + 0] = x;
        m[r * 5 + 1] = y;
        m[r * 5 + 2] = z;
        m[r * 5 + 3] = add(mul(add(add(sq(x), sq(y)), sq(z)), pow2(kScale)),
                           pow2(kWeightBits * rank_of(idx, 5, r)));
        m[r * 5 + 4] = one;
    }
    return det_sign(m, 5);
}

}  // namespace ref

// ---------------------------------------------------------------------------
// Naive double evaluations (what the predicates replace).
// ---------------------------------------------------------------------------

int sign_of(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

int naive_orient2d(Point2 a, Point2 b, Point2 c) {
    return sign_of((a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x));
}

int naive_incircle(Point2 a, Point2 b, Point2 c, Point2 d) {
    const double ax = a.x - d.x, ay = a.y - d.y, bx = b.x - d.x, by = b.y - d.y;
    const double cx = c.x - d.x, cy = c.y - d.y;
    return sign_of((ax * ax + ay * ay) * (bx * cy - cx * by) +
                   (bx * bx + by * by) * (cx * ay - ax * cy) +
                   (cx * cx + cy * cy) * (ax * by - bx * ay));
}

double det3(double a, double b, double c, double d, double e, double f, double g, double h,
            double i) {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

int naive_orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    return sign_of(det3(a.x - d.x, a.y - d.y, a.z - d.z, b.x - d.x, b.y - d.y, b.z - d.z,
                        c.x - d.x, c.y - d.y, c.z - d.z));
}

int naive_insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                   const Point3& e) {
    const Point3 p[4] = {a, b, c, d};
    double r[4][4];
    for (int i = 0; i < 4; ++i) {
        r[i][0] = p[i].x - e.x;
        r[i][1] = p[i].y - e.y;
        r[i][2] = p[i].z - e.z;
        r[i][3] = r[i][0] * r[i][0] + r[i][1] * r[i][1] + r[i][2] * r[i][2];
    }
    double det = 0.0;
    for (int k = 0; k < 4; ++k) {  // expand along the lift column
        double m[9];
        int w = 0;
        for (int i = 0; i < 4; ++i)
            if (i != k)
                for (int j = 0; j < 3; ++j) m[w++] = r[i][j];
        const double minor = det3(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
        det += ((k + 3) % 2 ? -1.0 : 1.0) * r[k][3] * minor;
    }
    return sign_of(det);
}

// ---------------------------------------------------------------------------
// Deterministic near-degenerate input generators.
// ---------------------------------------------------------------------------

using Rng = testrng::SplitMix64;

/// Range of the integer offsets (centers, bases) of the exact lattice inputs.
constexpr std::int64_t kOffsetRange = std::int64_t{1} << 20;

/// Largest number of ulps a generator moves a coordinate off the exact locus.
constexpr int kMaxNudge = 3;

/// v moved by k ulps (k may be negative).
double nudge(double v, int k) {
    const double toward = k > 0 ? std::numeric_limits<double>::infinity()
                                : -std::numeric_limits<double>::infinity();
    for (int i = 0; i < std::abs(k); ++i) v = std::nextafter(v, toward);
    return v;
}

/// v moved by a random number of ulps in [-kMaxNudge, kMaxNudge].
double jitter(Rng& r, double v) { return nudge(v, r.below(2 * kMaxNudge + 1) - kMaxNudge); }

Point2 jitter(Rng& r, Point2 p) { return {jitter(r, p.x), jitter(r, p.y)}; }
Point3 jitter(Rng& r, const Point3& p) { return {jitter(r, p.x), jitter(r, p.y), jitter(r, p.z)}; }

/// A random power of two in [2^lo, 2^hi].
double pow2_between(Rng& r, int lo, int hi) {
    return std::ldexp(1.0, static_cast<int>(r.between(lo, hi)));
}

Point2 random_point2(Rng& r, double scale) {
    return {r.uniform(-1, 1) * scale, r.uniform(-1, 1) * scale};
}
Point3 random_point3(Rng& r, double scale) {
    return {r.uniform(-1, 1) * scale, r.uniform(-1, 1) * scale, r.uniform(-1, 1) * scale};
}

/// Integer lattice points on the circle x^2 + y^2 = 65^2 (65 = 5 * 13 has
/// many), and on the sphere x^2 + y^2 + z^2 = 15^2.
constexpr int kCircleRadius = 65;
constexpr int kSphereRadius = 15;

std::vector<std::array<std::int64_t, 2>> circle_lattice() {
    std::vector<std::array<std::int64_t, 2>> out;
    for (int x = -kCircleRadius; x <= kCircleRadius; ++x)
        for (int y = -kCircleRadius; y <= kCircleRadius; ++y)
            if (x * x + y * y == kCircleRadius * kCircleRadius) out.push_back({x, y});
    return out;
}

std::vector<std::array<std::int64_t, 3>> sphere_lattice() {
    std::vector<std::array<std::int64_t, 3>> out;
    const int r = kSphereRadius;
    for (int x = -r; x <= r; ++x)
        for (int y = -r; y <= r; ++y)
            for (int z = -r; z <= r; ++z)
                if (x * x + y * y + z * z == r * r) out.push_back({x, y, z});
    return out;
}

/// k distinct entries of [0, n), in random order.
template <int K>
std::array<int, K> distinct(Rng& r, int n) {
    std::array<int, K> out{};
    for (int i = 0; i < K; ++i) {
        bool fresh = false;
        while (!fresh) {
            out[i] = r.below(n);
            fresh = std::find(out.begin(), out.begin() + i, out[i]) == out.begin() + i;
        }
    }
    return out;
}

using Tri2 = std::array<Point2, 3>;
using Quad2 = std::array<Point2, 4>;
using Quad3 = std::array<Point3, 4>;
using Quint3 = std::array<Point3, 5>;

/// The points rotated by a random amount so that the special one is not
/// always in the same argument position.
template <class A>
A shuffled(Rng& r, A pts) {
    for (std::size_t i = pts.size() - 1; i > 0; --i)
        std::swap(pts[i], pts[static_cast<std::size_t>(r.below(static_cast<int>(i) + 1))]);
    return pts;
}

Tri2 gen_orient2d(Rng& r) {
    Tri2 p;
    switch (r.below(4)) {
        case 0: {  // c on the line ab, rounded and moved a few ulps
            const double s = pow2_between(r, -20, 20);
            p[0] = random_point2(r, s);
            p[1] = random_point2(r, s);
            const double t = r.uniform(-2, 3);
            p[2] = jitter(r, Point2{p[0].x + t * (p[1].x - p[0].x), p[0].y + t * (p[1].y - p[0].y)});
            break;
        }
        case 1: {  // tiny offsets along a line on huge coordinates
            const Point2 base{r.uniform(1, 2) * pow2_between(r, 30, 50),
                              -r.uniform(1, 2) * pow2_between(r, 30, 50)};
            const double h = pow2_between(r, -10, 10);
            const Point2 dir{r.uniform(-1, 1) * h, r.uniform(-1, 1) * h};
            for (int i = 0; i < 3; ++i) {
                const double t = r.uniform(-3, 3);
                p[i] = jitter(r, Point2{base.x + t * dir.x, base.y + t * dir.y});
            }
            break;
        }
        case 2: {  // exactly collinear integer points, scaled by 2^k
            const std::int64_t ax = r.between(-kOffsetRange, kOffsetRange), ay = r.between(-kOffsetRange, kOffsetRange);
            const std::int64_t vx = r.between(-100, 100), vy = r.between(-100, 100);
            const double s = pow2_between(r, -30, 30);
            for (int i = 0; i < 3; ++i) {
                const std::int64_t k = r.between(-1000, 1000);
                p[i] = {static_cast<double>(ax + k * vx) * s, static_cast<double>(ay + k * vy) * s};
            }
            break;
        }
        default: {  // a near-duplicate point
            p[0] = random_point2(r, 1.0);
            p[1] = random_point2(r, 1.0);
            p[2] = jitter(r, p[r.below(2)]);
            break;
        }
    }
    return shuffled(r, p);
}

Quad2 gen_incircle(Rng& r, const std::vector<std::array<std::int64_t, 2>>& lattice) {
    Quad2 p;
    switch (r.below(4)) {
        case 0: {  // on a circle, rounded and moved a few ulps
            const double s = pow2_between(r, -20, 20);
            const Point2 c = random_point2(r, s);
            const double rad = s * r.uniform(0.1, 2.0);
            for (Point2& q : p) {
                const double t = r.uniform(0, 2 * M_PI);
                q = jitter(r, Point2{c.x + rad * std::cos(t), c.y + rad * std::sin(t)});
            }
            break;
        }
        case 1: {  // exactly cocircular lattice points, sometimes one moved an ulp
            const auto pick = distinct<4>(r, static_cast<int>(lattice.size()));
            const std::int64_t cx = r.between(-kOffsetRange, kOffsetRange), cy = r.between(-kOffsetRange, kOffsetRange);
            const double s = pow2_between(r, -30, 30);
            for (int i = 0; i < 4; ++i)
                p[i] = {static_cast<double>(cx + lattice[pick[i]][0]) * s,
                        static_cast<double>(cy + lattice[pick[i]][1]) * s};
            if (r.below(2)) p[0].x = nudge(p[0].x, r.below(2) ? 1 : -1);
            break;
        }
        case 2: {  // three nearly collinear points and one nearby
            const Tri2 t = gen_orient2d(r);
            for (int i = 0; i < 3; ++i) p[i] = t[i];
            p[3] = jitter(r, Point2{(t[0].x + t[1].x) / 2, (t[0].y + t[1].y) / 2});
            break;
        }
        default: {  // a small circle on huge coordinates
            const Point2 c{r.uniform(1, 2) * pow2_between(r, 30, 45),
                           r.uniform(1, 2) * pow2_between(r, 30, 45)};
            const double rad = pow2_between(r, -5, 5);
            for (Point2& q : p) {
                const double t = r.uniform(0, 2 * M_PI);
                q = jitter(r, Point2{c.x + rad * std::cos(t), c.y + rad * std::sin(t)});
            }
            break;
        }
    }
    return shuffled(r, p);
}

Point3 add3(const Point3& a, const Point3& b, double s) {
    return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z};
}
Point3 sub3(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

Quad3 gen_orient3d(Rng& r) {
    Quad3 p;
    switch (r.below(4)) {
        case 0: {  // d on the plane abc, rounded and moved a few ulps
            const double s = pow2_between(r, -20, 20);
            for (int i = 0; i < 3; ++i) p[i] = random_point3(r, s);
            const Point3 u = sub3(p[1], p[0]), v = sub3(p[2], p[0]);
            p[3] = jitter(r, add3(add3(p[0], u, r.uniform(-2, 2)), v, r.uniform(-2, 2)));
            break;
        }
        case 1: {  // exactly coplanar integer points, scaled by 2^k
            std::int64_t base[3], u[3], v[3];
            for (int k = 0; k < 3; ++k) {
                base[k] = r.between(-kOffsetRange, kOffsetRange);
                u[k] = r.between(-100, 100);
                v[k] = r.between(-100, 100);
            }
            const double s = pow2_between(r, -30, 30);
            for (Point3& q : p) {
                const std::int64_t i = r.between(-1000, 1000), j = r.between(-1000, 1000);
                q = {static_cast<double>(base[0] + i * u[0] + j * v[0]) * s,
                     static_cast<double>(base[1] + i * u[1] + j * v[1]) * s,
                     static_cast<double>(base[2] + i * u[2] + j * v[2]) * s};
            }
            break;
        }
        case 2: {  // a small plane on huge coordinates
            const Point3 base{r.uniform(1, 2) * pow2_between(r, 30, 45),
                              r.uniform(1, 2) * pow2_between(r, 30, 45),
                              -r.uniform(1, 2) * pow2_between(r, 30, 45)};
            const double h = pow2_between(r, -5, 5);
            const Point3 u = random_point3(r, h), v = random_point3(r, h);
            for (Point3& q : p) q = jitter(r, add3(add3(base, u, r.uniform(-2, 2)), v, r.uniform(-2, 2)));
            break;
        }
        default: {  // three nearly collinear points: orient3d is (nearly) zero
            const double s = pow2_between(r, -10, 10);
            p[0] = random_point3(r, s);
            p[1] = random_point3(r, s);
            p[2] = jitter(r, add3(p[0], sub3(p[1], p[0]), r.uniform(-2, 3)));
            p[3] = random_point3(r, s);
            break;
        }
    }
    return shuffled(r, p);
}

/// A random direction (not uniform on the sphere; it need not be).
Point3 random_direction(Rng& r) {
    for (;;) {
        const Point3 v = random_point3(r, 1.0);
        const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (n > 0.1) return {v.x / n, v.y / n, v.z / n};
    }
}

Quint3 gen_insphere(Rng& r, const std::vector<std::array<std::int64_t, 3>>& lattice) {
    Quint3 p;
    switch (r.below(4)) {
        case 0: {  // on a sphere, rounded and moved a few ulps
            const double s = pow2_between(r, -20, 20);
            const Point3 c = random_point3(r, s);
            const double rad = s * r.uniform(0.1, 2.0);
            for (Point3& q : p) q = jitter(r, add3(c, random_direction(r), rad));
            break;
        }
        case 1: {  // exactly cospherical lattice points, sometimes one moved an ulp
            const auto pick = distinct<5>(r, static_cast<int>(lattice.size()));
            std::int64_t c[3];
            for (std::int64_t& ck : c) ck = r.between(-kOffsetRange, kOffsetRange);
            const double s = pow2_between(r, -30, 30);
            for (int i = 0; i < 5; ++i)
                p[i] = {static_cast<double>(c[0] + lattice[pick[i]][0]) * s,
                        static_cast<double>(c[1] + lattice[pick[i]][1]) * s,
                        static_cast<double>(c[2] + lattice[pick[i]][2]) * s};
            if (r.below(2)) p[0].z = nudge(p[0].z, r.below(2) ? 1 : -1);
            break;
        }
        case 2: {  // a small sphere on huge coordinates
            const Point3 c{r.uniform(1, 2) * pow2_between(r, 30, 40),
                           -r.uniform(1, 2) * pow2_between(r, 30, 40),
                           r.uniform(1, 2) * pow2_between(r, 30, 40)};
            const double rad = pow2_between(r, -3, 3);
            for (Point3& q : p) q = jitter(r, add3(c, random_direction(r), rad));
            break;
        }
        default: {  // five nearly coplanar points
            const Quad3 t = gen_orient3d(r);
            for (int i = 0; i < 4; ++i) p[i] = t[i];
            const Point3 u = sub3(t[1], t[0]), v = sub3(t[2], t[0]);
            p[4] = jitter(r, add3(add3(t[0], u, r.uniform(-1, 2)), v, r.uniform(-1, 2)));
            break;
        }
    }
    return shuffled(r, p);
}

// Call adapters: one signature per predicate over an argument array.
int lib(const Tri2& p, PredicateCounters* k = nullptr) {
    return to_int(cmbg::orient2d(p[0], p[1], p[2], k));
}
int lib(const Quad2& p, PredicateCounters* k = nullptr) {
    return to_int(cmbg::incircle(p[0], p[1], p[2], p[3], k));
}
int lib(const Quad3& p, PredicateCounters* k = nullptr) {
    return to_int(cmbg::orient3d(p[0], p[1], p[2], p[3], k));
}
int lib(const Quint3& p, PredicateCounters* k = nullptr) {
    return to_int(cmbg::insphere(p[0], p[1], p[2], p[3], p[4], k));
}
int reference(const Tri2& p) { return ref::orient2d(p[0], p[1], p[2]); }
int reference(const Quad2& p) { return ref::incircle(p[0], p[1], p[2], p[3]); }
int reference(const Quad3& p) { return ref::orient3d(p[0], p[1], p[2], p[3]); }
int reference(const Quint3& p) { return ref::insphere(p[0], p[1], p[2], p[3], p[4]); }
int naive(const Tri2& p) { return naive_orient2d(p[0], p[1], p[2]); }
int naive(const Quad2& p) { return naive_incircle(p[0], p[1], p[2], p[3]); }
int naive(const Quad3& p) { return naive_orient3d(p[0], p[1], p[2], p[3]); }
int naive(const Quint3& p) { return naive_insphere(p[0], p[1], p[2], p[3], p[4]); }

Point2 scaled(Point2 p, int k) { return {std::ldexp(p.x, k), std::ldexp(p.y, k)}; }
Point3 scaled(const Point3& p, int k) {
    return {std::ldexp(p.x, k), std::ldexp(p.y, k), std::ldexp(p.z, k)};
}
template <class A>
A scaled_all(const A& pts, int k) {
    A out = pts;
    for (auto& q : out) q = scaled(q, k);
    return out;
}

/// Tallies of one agreement run.
struct Agreement {
    int cases = 0, mismatches = 0, zeros = 0, naive_wrong = 0;
    int first_bad = -1;
};

template <class Gen>
Agreement check_agreement(Gen gen, int cases) {
    Agreement a;
    for (int i = 0; i < cases; ++i) {
        const auto pts = gen();
        const int want = reference(pts);
        ++a.cases;
        if (want == 0) ++a.zeros;
        if (lib(pts) != want) {
            ++a.mismatches;
            if (a.first_bad < 0) a.first_bad = i;
        }
        if (naive(pts) != want) ++a.naive_wrong;
    }
    return a;
}

/// Shared assertions of an agreement run: no mismatch, and the inputs were
/// hard (exact zeros present, naive doubles often wrong).
void expect_agreement(const Agreement& a) {
    CHECK(a.cases >= kCases);
    CHECK_MESSAGE(a.mismatches == 0, "first mismatching case: " << a.first_bad);
    CHECK(a.zeros > a.cases / 20);
    CHECK(a.naive_wrong > a.cases / 100);
}

/// Parity of a permutation (+1 even, -1 odd).
template <std::size_t K>
int parity(const std::array<int, K>& perm) {
    int s = 1;
    for (std::size_t i = 0; i < K; ++i)
        for (std::size_t j = i + 1; j < K; ++j)
            if (perm[i] > perm[j]) s = -s;
    return s;
}

/// For every permutation of the arguments, sign == parity * sign(identity).
template <class A>
bool antisymmetric(const A& pts) {
    constexpr std::size_t K = std::tuple_size<A>::value;
    std::array<int, K> perm;
    for (std::size_t i = 0; i < K; ++i) perm[i] = static_cast<int>(i);
    const int base = lib(pts);
    do {
        A q;
        for (std::size_t i = 0; i < K; ++i) q[i] = pts[static_cast<std::size_t>(perm[i])];
        if (lib(q) != parity(perm) * base) return false;
    } while (std::next_permutation(perm.begin(), perm.end()));
    return true;
}

/// Bits the given coordinates need as integers times one power of two
/// (the measure of dynamic range that predicates.hpp documents).
int coordinate_bits(const double* v, int n) {
    int top = std::numeric_limits<int>::min(), lowest = std::numeric_limits<int>::max();
    for (int i = 0; i < n; ++i) {
        if (v[i] == 0.0) continue;
        int e = 0;
        const double f = std::frexp(std::fabs(v[i]), &e);
        std::uint64_t m = static_cast<std::uint64_t>(std::ldexp(f, 53));
        e -= 53;
        while ((m & 1u) == 0) {
            m >>= 1;
            ++e;
        }
        lowest = std::min(lowest, e);
        top = std::max(top, std::ilogb(v[i]));
    }
    return top == std::numeric_limits<int>::min() ? 0 : top - lowest + 1;
}

}  // namespace

TEST_SUITE("predicates") {

TEST_CASE("orient2d agrees with the exact reference on near-degenerate input") {
    Rng r(0x0201);
    expect_agreement(check_agreement([&] { return gen_orient2d(r); }, kCases));
}

TEST_CASE("incircle agrees with the exact reference on near-degenerate input") {
    Rng r(0x0202);
    const auto lattice = circle_lattice();
    REQUIRE(lattice.size() >= 12);
    expect_agreement(check_agreement([&] { return gen_incircle(r, lattice); }, kCases));
}

TEST_CASE("orient3d agrees with the exact reference on near-degenerate input") {
    Rng r(0x0203);
    expect_agreement(check_agreement([&] { return gen_orient3d(r); }, kCases));
}

TEST_CASE("insphere agrees with the exact reference on near-degenerate input") {
    Rng r(0x0204);
    const auto lattice = sphere_lattice();
    REQUIRE(lattice.size() >= 12);
    expect_agreement(check_agreement([&] { return gen_insphere(r, lattice); }, kCases));
}

TEST_CASE("the reference itself: sign conventions on hand-checked configurations") {
    // Guards the reference against sharing a sign error with the library.
    CHECK(ref::orient2d({0, 0}, {1, 0}, {0, 1}) == 1);
    CHECK(ref::incircle({0, 0}, {1, 0}, {0, 1}, {0.5, 0.5}) == 1);
    CHECK(ref::incircle({0, 0}, {1, 0}, {0, 1}, {1, 1}) == 0);
    CHECK(ref::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}) == 1);
    CHECK(ref::insphere({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, {0.1, 0.1, -0.1}) == 1);
    CHECK(ref::insphere({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, {5, 5, 5}) == -1);
    // A determinant spanning about 2000 bits: 2^1000 * 2^-1074.
    CHECK(ref::orient2d({0, 0}, {0x1p1000, 0}, {0, 0x1p-1074}) == 1);
}

TEST_CASE("classic failure grid: 256x256 ulp grid around a point of the line y = x") {
    // Kettner et al., "Classroom examples of robustness problems": p moves on
    // the 2^-53 grid around (0.5, 0.5), q and r lie on y = x. p is left of
    // q->r exactly when its y exceeds its x: the exact answer is sign(j - i).
    constexpr int kGrid = 256;
    constexpr double kUlpHalf = 0x1p-53;  // ulp of 0.5
    const Point2 q{12, 12}, rr{24, 24};
    int wrong = 0, inconsistent = 0, naive_wrong = 0, naive_inconsistent = 0;
    for (int i = 0; i < kGrid; ++i) {
        for (int j = 0; j < kGrid; ++j) {
            const Point2 p{0.5 + i * kUlpHalf, 0.5 + j * kUlpHalf};
            const int want = (j > i) - (j < i);
            const int s1 = to_int(cmbg::orient2d(p, q, rr));
            const int s2 = to_int(cmbg::orient2d(q, rr, p));
            const int s3 = to_int(cmbg::orient2d(rr, p, q));
            const int s4 = -to_int(cmbg::orient2d(q, p, rr));
            wrong += s1 != want;
            inconsistent += !(s1 == s2 && s2 == s3 && s3 == s4);
            const int n1 = naive_orient2d(p, q, rr), n2 = naive_orient2d(q, rr, p);
            const int n3 = naive_orient2d(rr, p, q);
            naive_wrong += n1 != want;
            naive_inconsistent += !(n1 == n2 && n2 == n3);
        }
    }
    CHECK(wrong == 0);
    CHECK(inconsistent == 0);
    // The grid is the classic failure: naive doubles get many signs wrong
    // and disagree between rotations of the same triangle.
    CHECK(naive_wrong > kGrid * kGrid / 10);
    CHECK(naive_inconsistent > kGrid * kGrid / 10);
    // The reference agrees with the closed form on a sample of the grid.
    for (int i = 0; i < kGrid; i += 17)
        for (int j = 0; j < kGrid; j += 13)
            CHECK(ref::orient2d({0.5 + i * kUlpHalf, 0.5 + j * kUlpHalf}, q, rr) ==
                  (j > i) - (j < i));
}

TEST_CASE("classic failure grid: a line of slope near 1, and an incircle grid") {
    // As above, but the line through q and r is not y = x; the grid of
    // 256x256 ulps is centred on the (rounded) point of the line at x = 0.5,
    // so both sides and the naive failures around the line are exercised.
    const Point2 q{17.300000000000001, 17.300000000000001};
    const Point2 rr{24.00000000000005, 24.0000000000000053};
    const Point2 p0{0.5, q.y + (0.5 - q.x) * (rr.y - q.y) / (rr.x - q.x)};
    int wrong = 0, naive_wrong = 0, positives = 0, negatives = 0;
    for (int i = -128; i < 128; ++i) {
        for (int j = -128; j < 128; ++j) {
            const Point2 p{nudge(p0.x, i), nudge(p0.y, j)};
            const int want = ref::orient2d(p, q, rr);
            wrong += to_int(cmbg::orient2d(p, q, rr)) != want;
            naive_wrong += naive_orient2d(p, q, rr) != want;
            positives += want > 0;
            negatives += want < 0;
        }
    }
    CHECK(wrong == 0);
    CHECK(naive_wrong > 0);
    CHECK(positives > 0);
    CHECK(negatives > 0);

    // d moves on the ulp grid around (0, -1), a point of the unit circle.
    const Point2 a{1, 0}, b{0, 1}, c{-1, 0};
    wrong = 0;
    naive_wrong = 0;
    for (int i = -64; i < 64; ++i) {
        for (int j = -64; j < 64; ++j) {
            const Point2 d{i * 0x1p-60, nudge(-1.0, j)};
            const int want = ref::incircle(a, b, c, d);
            wrong += to_int(cmbg::incircle(a, b, c, d)) != want;
            naive_wrong += naive_incircle(a, b, c, d) != want;
        }
    }
    CHECK(wrong == 0);
}

TEST_CASE("scale invariance: inputs scaled by 2^-500 ... 2^500 give identical signs") {
    Rng r(0x0205);
    const auto circle = circle_lattice();
    const auto sphere = sphere_lattice();
    constexpr int kMinScale = -500, kMaxScale = 500, kScaleStep = 50;
    std::vector<int> scales;
    for (int k = kMinScale; k <= kMaxScale; k += kScaleStep) scales.push_back(k);
    for (int k : {-499, -1, 1, 499}) scales.push_back(k);
    int bad = 0, cases = 0;
    auto run = [&](const auto& pts) {
        const int want = reference(pts);
        ++cases;
        for (int k : scales) {
            const auto s = scaled_all(pts, k);
            // The scaling must itself be exact for the comparison to mean anything.
            REQUIRE(reference(scaled_all(s, -k)) == want);
            if (lib(s) != want) ++bad;
        }
    };
    for (int i = 0; i < kPropertyCases; ++i) {
        run(gen_orient2d(r));
        run(gen_incircle(r, circle));
        run(gen_orient3d(r));
        run(gen_insphere(r, sphere));
    }
    CHECK(cases == 4 * kPropertyCases);
    CHECK(bad == 0);
}

TEST_CASE("rescaling edge cases: subnormal, huge, overflowing differences, zeros") {
    Rng r(0x0206);
    const auto circle = circle_lattice();
    const auto sphere = sphere_lattice();
    int bad = 0;
    auto check_at = [&](const auto& pts) {
        if (lib(pts) != reference(pts)) ++bad;
    };
    for (int i = 0; i < kPropertyCases; ++i) {
        // Exactly degenerate lattice inputs, then moved to the subnormal range
        // (multiples of 2^-1074) and near the top of the double range, where
        // the differences of coordinates overflow.
        const auto o2 = gen_orient2d(r);
        const auto c2 = gen_incircle(r, circle);
        const auto o3 = gen_orient3d(r);
        const auto s3 = gen_insphere(r, sphere);
        for (int k : {-1074 + 60, -1000, 900, 960}) {
            // Only where the scaling is exact (no bits lost to underflow).
            auto exact = [&](const auto& pts) {
                const auto s = scaled_all(pts, k);
                return reference(scaled_all(s, -k)) == reference(pts);
            };
            if (exact(o2)) check_at(scaled_all(o2, k));
            if (exact(c2)) check_at(scaled_all(c2, k));
            if (exact(o3)) check_at(scaled_all(o3, k));
            if (exact(s3)) check_at(scaled_all(s3, k));
        }
    }
    CHECK(bad == 0);

    // Integer multiples of the smallest subnormal.
    constexpr double kTiny = std::numeric_limits<double>::denorm_min();
    for (int i = 0; i < kPropertyCases; ++i) {
        auto t = [&] { return static_cast<double>(r.between(-40, 40)) * kTiny; };
        check_at(Tri2{Point2{t(), t()}, Point2{t(), t()}, Point2{t(), t()}});
        check_at(Quad2{Point2{t(), t()}, Point2{t(), t()}, Point2{t(), t()}, Point2{t(), t()}});
        check_at(Quad3{Point3{t(), t(), t()}, Point3{t(), t(), t()}, Point3{t(), t(), t()},
                       Point3{t(), t(), t()}});
        check_at(Quint3{Point3{t(), t(), t()}, Point3{t(), t(), t()}, Point3{t(), t(), t()},
                        Point3{t(), t(), t()}, Point3{t(), t(), t()}});
    }
    CHECK(bad == 0);

    // Near the largest double: differences like max - (-max) overflow.
    constexpr double kMax = std::numeric_limits<double>::max();
    CHECK(cmbg::orient2d({-kMax, -kMax}, {kMax, kMax}, {0, 0}) == Sign::Zero);
    CHECK(cmbg::orient2d({-kMax, -kMax}, {kMax, kMax}, {0, 0x1p524}) == Sign::Positive);
    CHECK(cmbg::orient2d({-kMax, -kMax}, {kMax, kMax}, {0x1p524, 0}) == Sign::Negative);
    CHECK(cmbg::incircle({kMax, 0}, {0, kMax}, {-kMax, 0}, {0, -kMax}) == Sign::Zero);
    CHECK(cmbg::incircle({kMax, 0}, {0, kMax}, {-kMax, 0}, {0, 0}) == Sign::Positive);
    CHECK(cmbg::orient3d({kMax, 0, 0}, {0, kMax, 0}, {-kMax, -kMax, 0}, {0, 0, kMax}) ==
          Sign::Negative);
    CHECK(cmbg::insphere({kMax, 0, 0}, {0, kMax, 0}, {-kMax, 0, 0}, {0, 0, -kMax},
                         {0, 0, kMax}) == Sign::Zero);
    CHECK(cmbg::insphere({kMax, 0, 0}, {0, kMax, 0}, {-kMax, 0, 0}, {0, 0, -kMax},
                         {0, 0, 0}) == Sign::Positive);

    // Zeros: all points at the origin, repeated points.
    const Point2 o2{0, 0};
    const Point3 o3{0, 0, 0}, x3{1, 2, 3};
    CHECK(cmbg::orient2d(o2, o2, o2) == Sign::Zero);
    CHECK(cmbg::incircle(o2, o2, o2, o2) == Sign::Zero);
    CHECK(cmbg::orient3d(o3, o3, o3, o3) == Sign::Zero);
    CHECK(cmbg::insphere(o3, o3, o3, o3, o3) == Sign::Zero);
    CHECK(cmbg::orient2d({1, 2}, {1, 2}, {3, 5}) == Sign::Zero);
    CHECK(cmbg::orient3d(x3, {4, 5, 6}, x3, {7, 8, 10}) == Sign::Zero);
    CHECK(cmbg::insphere(x3, {4, 5, 6}, {7, 8, 10}, x3, {0, 1, 0}) == Sign::Zero);
}

TEST_CASE("sign symmetry: odd permutations of the arguments flip the sign") {
    Rng r(0x0207);
    const auto circle = circle_lattice();
    const auto sphere = sphere_lattice();
    int bad2 = 0, badc = 0, bad3 = 0, bads = 0;
    for (int i = 0; i < kPropertyCases; ++i) {
        bad2 += !antisymmetric(gen_orient2d(r));
        badc += !antisymmetric(gen_incircle(r, circle));
        bad3 += !antisymmetric(gen_orient3d(r));
        if (i % 4 == 0) bads += !antisymmetric(gen_insphere(r, sphere));  // 120 perms each
    }
    CHECK(bad2 == 0);
    CHECK(badc == 0);
    CHECK(bad3 == 0);
    CHECK(bads == 0);
}

TEST_CASE("symbolic perturbation: incircle_sos") {
    Rng r(0x0208);
    // Pools rich in exact ties: a 4x4 integer grid (collinear and cocircular
    // quadruples everywhere) and the lattice points of one circle.
    std::vector<std::array<std::int64_t, 2>> grid;
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y) grid.push_back({x, y});
    const auto circle = circle_lattice();
    int ties = 0, collinear = 0, bad_value = 0, bad_zero = 0, bad_weighted = 0, bad_perm = 0;
    const int cases = 8 * kPropertyCases;
    for (int i = 0; i < cases; ++i) {
        const auto& pool = r.below(2) ? grid : circle;
        const auto pick = distinct<4>(r, static_cast<int>(pool.size()));
        std::array<std::array<std::int64_t, 2>, 4> ip;
        Quad2 p;
        std::uint32_t idx[4];
        for (int k = 0; k < 4; ++k) {
            ip[k] = pool[pick[k]];
            p[k] = {static_cast<double>(ip[k][0]), static_cast<double>(ip[k][1])};
            bool fresh = false;
            while (!fresh) {  // distinct indices anywhere in the uint32 range
                idx[k] = static_cast<std::uint32_t>(r.next());
                fresh = std::find(idx, idx + k, idx[k]) == idx + k;
            }
        }
        const int s = to_int(cmbg::incircle_sos(p[0], p[1], p[2], p[3], idx[0], idx[1], idx[2], idx[3]));
        const int exact = reference(p);
        bool all_collinear = true;
        for (int k = 0; k < 4; ++k) {
            Tri2 t;
            for (int j = 0, w = 0; j < 4; ++j)
                if (j != k) t[w++] = p[j];
            all_collinear = all_collinear && reference(t) == 0;
        }
        ties += exact == 0;
        collinear += all_collinear;
        if (exact != 0 && s != exact) ++bad_value;
        if ((s == 0) != all_collinear) ++bad_zero;
        if (s != ref::incircle_weighted(ip, idx)) ++bad_weighted;
        // Antisymmetric under every permutation of the (point, index) pairs.
        std::array<int, 4> perm{0, 1, 2, 3};
        do {
            const int sp = to_int(cmbg::incircle_sos(p[perm[0]], p[perm[1]], p[perm[2]], p[perm[3]],
                                                     idx[perm[0]], idx[perm[1]], idx[perm[2]],
                                                     idx[perm[3]]));
            if (sp != parity(perm) * s) ++bad_perm;
        } while (std::next_permutation(perm.begin(), perm.end()));
    }
    CHECK(ties > cases / 10);  // the pools do exercise the tie-breaking
    CHECK(collinear > 0);
    CHECK(bad_value == 0);
    CHECK(bad_zero == 0);
    CHECK(bad_weighted == 0);
    CHECK(bad_perm == 0);
}

TEST_CASE("symbolic perturbation: insphere_sos") {
    Rng r(0x0209);
    // Pools rich in ties: the 3x3x3 integer grid (coplanar and cospherical
    // quintuples) and the lattice points of one sphere (circles on it).
    std::vector<std::array<std::int64_t, 3>> grid;
    for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y)
            for (int z = 0; z < 3; ++z) grid.push_back({x, y, z});
    const auto sphere = sphere_lattice();
    int ties = 0, coplanar = 0, bad_value = 0, bad_zero = 0, bad_weighted = 0, bad_perm = 0;
    const int cases = 4 * kPropertyCases;
    for (int i = 0; i < cases; ++i) {
        const auto& pool = r.below(2) ? grid : sphere;
        const auto pick = distinct<5>(r, static_cast<int>(pool.size()));
        std::array<std::array<std::int64_t, 3>, 5> ip;
        Quint3 p;
        std::uint32_t idx[5];
        for (int k = 0; k < 5; ++k) {
            ip[k] = pool[pick[k]];
            p[k] = {static_cast<double>(ip[k][0]), static_cast<double>(ip[k][1]),
                    static_cast<double>(ip[k][2])};
            bool fresh = false;
            while (!fresh) {
                idx[k] = static_cast<std::uint32_t>(r.next());
                fresh = std::find(idx, idx + k, idx[k]) == idx + k;
            }
        }
        auto sos = [&](const std::array<int, 5>& q) {
            return to_int(cmbg::insphere_sos(p[q[0]], p[q[1]], p[q[2]], p[q[3]], p[q[4]], idx[q[0]],
                                             idx[q[1]], idx[q[2]], idx[q[3]], idx[q[4]]));
        };
        std::array<int, 5> perm{0, 1, 2, 3, 4};
        const int s = sos(perm);
        const int exact = reference(p);
        bool all_coplanar = true;
        for (int k = 0; k < 5; ++k) {
            Quad3 t;
            for (int j = 0, w = 0; j < 5; ++j)
                if (j != k) t[w++] = p[j];
            all_coplanar = all_coplanar && reference(t) == 0;
        }
        ties += exact == 0;
        coplanar += all_coplanar;
        if (exact != 0 && s != exact) ++bad_value;
        if ((s == 0) != all_coplanar) ++bad_zero;
        if (s != ref::insphere_weighted(ip, idx)) ++bad_weighted;
        if (i % 4 == 0) {  // all 120 permutations of the (point, index) pairs
            do {
                if (sos(perm) != parity(perm) * s) ++bad_perm;
            } while (std::next_permutation(perm.begin(), perm.end()));
        }
    }
    CHECK(ties > cases / 10);
    CHECK(coplanar > 0);
    CHECK(bad_value == 0);
    CHECK(bad_zero == 0);
    CHECK(bad_weighted == 0);
    CHECK(bad_perm == 0);
}

TEST_CASE("symbolic perturbation: a cocircular square grid gets one consistent answer") {
    // Every unit square of a grid is cocircular; with indices row-major the
    // perturbation decides each one, and the decision is the same whichever
    // triangle of the square is asked about the fourth corner.
    constexpr int kSide = 6;
    auto id = [&](int x, int y) { return static_cast<std::uint32_t>(y * kSide + x); };
    int bad = 0, zeros = 0;
    for (int y = 0; y + 1 < kSide; ++y) {
        for (int x = 0; x + 1 < kSide; ++x) {
            const Point2 a{double(x), double(y)}, b{double(x + 1), double(y)};
            const Point2 c{double(x + 1), double(y + 1)}, d{double(x), double(y + 1)};
            // abc is counter-clockwise: d inside its perturbed circle iff ...
            const Sign s1 = cmbg::incircle_sos(a, b, c, d, id(x, y), id(x + 1, y), id(x + 1, y + 1),
                                               id(x, y + 1));
            // ... b is outside the perturbed circle of the ccw triangle c, d, a.
            const Sign s2 = cmbg::incircle_sos(c, d, a, b, id(x + 1, y + 1), id(x, y + 1), id(x, y),
                                               id(x + 1, y));
            zeros += s1 == Sign::Zero;
            bad += s2 != s1;  // an even permutation of the pairs (a b c d) -> (c d a b)
        }
    }
    CHECK(zeros == 0);
    CHECK(bad == 0);
}

TEST_CASE("PredicateCounters: how often the exact stage runs") {
    Rng r(0x020a);
    const auto circle = circle_lattice();
    const auto sphere = sphere_lattice();
    auto fraction = [](std::uint64_t exact, std::uint64_t calls) {
        return calls == 0 ? 0.0 : static_cast<double>(exact) / static_cast<double>(calls);
    };
    // Random points in the unit cube: the filter decides (nearly) everything.
    PredicateCounters rnd;
    for (int i = 0; i < kCases; ++i) {
        (void)lib(Tri2{random_point2(r, 1), random_point2(r, 1), random_point2(r, 1)}, &rnd);
        (void)lib(Quad2{random_point2(r, 1), random_point2(r, 1), random_point2(r, 1),
                        random_point2(r, 1)},
                  &rnd);
        (void)lib(Quad3{random_point3(r, 1), random_point3(r, 1), random_point3(r, 1),
                        random_point3(r, 1)},
                  &rnd);
        (void)lib(Quint3{random_point3(r, 1), random_point3(r, 1), random_point3(r, 1),
                         random_point3(r, 1), random_point3(r, 1)},
                  &rnd);
    }
    CHECK(rnd.orient2d_calls == static_cast<std::uint64_t>(kCases));
    CHECK(rnd.insphere_calls == static_cast<std::uint64_t>(kCases));
    CHECK(fraction(rnd.orient2d_exact, rnd.orient2d_calls) < 0.001);
    CHECK(fraction(rnd.incircle_exact, rnd.incircle_calls) < 0.001);
    CHECK(fraction(rnd.orient3d_exact, rnd.orient3d_calls) < 0.001);
    CHECK(fraction(rnd.insphere_exact, rnd.insphere_calls) < 0.001);

    // Near-degenerate generators: the exact stage runs often.
    PredicateCounters near;
    for (int i = 0; i < kCases / 10; ++i) {
        (void)lib(gen_orient2d(r), &near);
        (void)lib(gen_incircle(r, circle), &near);
        (void)lib(gen_orient3d(r), &near);
        (void)lib(gen_insphere(r, sphere), &near);
    }
    CHECK(fraction(near.orient2d_exact, near.orient2d_calls) > 0.3);
    CHECK(fraction(near.incircle_exact, near.incircle_calls) > 0.3);
    CHECK(fraction(near.orient3d_exact, near.orient3d_calls) > 0.3);
    CHECK(fraction(near.insphere_exact, near.insphere_calls) > 0.3);

    // Exact zeros can never be certified by the filter: every call is exact.
    PredicateCounters zero;
    int nonzero = 0;
    for (int i = 0; i < kPropertyCases; ++i) {
        const double t = static_cast<double>(r.between(-1000, 1000));
        nonzero += to_int(cmbg::orient2d({1, 2}, {3, 5}, {1 + 2 * t, 2 + 3 * t}, &zero)) != 0;
        const auto& u = circle[static_cast<std::size_t>(r.below(static_cast<int>(circle.size())))];
        nonzero += to_int(cmbg::incircle({65, 0}, {0, 65}, {-65, 0},
                                         {double(u[0]), double(u[1])}, &zero)) != 0;
        const double s = static_cast<double>(r.between(-1000, 1000));
        nonzero += to_int(cmbg::orient3d({0, 0, 1}, {1, 0, 2}, {0, 1, 3}, {t, s, 1 + t + 2 * s},
                                         &zero)) != 0;
        const auto& v = sphere[static_cast<std::size_t>(r.below(static_cast<int>(sphere.size())))];
        nonzero += to_int(cmbg::insphere({15, 0, 0}, {0, 15, 0}, {-15, 0, 0}, {0, 0, -15},
                                         {double(v[0]), double(v[1]), double(v[2])}, &zero)) != 0;
    }
    CHECK(nonzero == 0);
    CHECK(zero.orient2d_exact == zero.orient2d_calls);
    CHECK(zero.incircle_exact == zero.incircle_calls);
    CHECK(zero.orient3d_exact == zero.orient3d_calls);
    CHECK(zero.insphere_exact == zero.insphere_calls);
    CHECK(zero.insphere_calls == static_cast<std::uint64_t>(kPropertyCases));

    // The symbolic variants count their cofactor evaluations too.
    PredicateCounters sos;
    (void)cmbg::incircle_sos({0, 0}, {1, 0}, {1, 1}, {0, 1}, 0, 1, 2, 3, &sos);
    CHECK(sos.incircle_calls == 1);
    CHECK(sos.incircle_exact == 1);
    CHECK(sos.orient2d_calls >= 1);
}

TEST_CASE("dynamic range: exact when one call mixes coordinates near 1 with tiny ones") {
    // Regression: the exact stage used to rescale the largest coordinate to
    // [1, 2), and the error terms of the expansion arithmetic underflowed as
    // soon as the coordinates of a call, as integers times one power of two,
    // needed more than 1074/d bits (e.g. insphere of points of the unit
    // sphere within 2^-300 of a pole: wrong signs). Now the rescaling target
    // is raised (exact up to kExactBits*) and wider calls take a big-integer
    // path. The cases below cover spans up to ~1070 bits.
    Rng r(0x020b);
    struct Tally {
        int bad = 0, beyond_old = 0, beyond_expansions = 0;
    } t2, tc, t3, ts;
    auto note = [](Tally& t, bool bad, int bits, int degree, int exact_bits) {
        t.bad += bad;
        t.beyond_old += bits > 1074 / degree;
        t.beyond_expansions += bits > exact_bits;
    };
    for (int i = 0; i < 4 * kPropertyCases; ++i) {
        const double tiny = std::ldexp(1.0, -r.below(1000));
        {  // a near-collinear triple squashed in y
            Tri2 p = gen_orient2d(r);
            for (auto& q : p) q.y *= tiny;
            if (r.below(2))
                for (auto& q : p) q.x -= p[0].x;
            note(t2, lib(p) != reference(p), coordinate_bits(&p[0].x, 6), 2,
                 cmbg::detail::kExactBitsOrient2d);
        }
        {  // points of the unit circle within `tiny` of angle 0, maybe (-1, 0)
            Quad2 p;
            for (auto& q : p) {
                const double th = r.uniform(-1, 1) * tiny;
                q = jitter(r, Point2{std::cos(th), std::sin(th)});
            }
            if (r.below(2)) p[static_cast<std::size_t>(r.below(4))] = {-1, 0};
            note(tc, lib(p) != reference(p), coordinate_bits(&p[0].x, 8), 4,
                 cmbg::detail::kExactBitsIncircle);
        }
        {  // a near-coplanar quadruple squashed in z (and maybe y)
            Quad3 p = gen_orient3d(r);
            for (auto& q : p) q.z *= tiny;
            if (r.below(2))
                for (auto& q : p) q.y *= tiny;
            note(t3, lib(p) != reference(p), coordinate_bits(&p[0].x, 12), 3,
                 cmbg::detail::kExactBitsOrient3d);
        }
        {  // points of the unit sphere within `tiny` of the pole, maybe the other pole
            Quint3 p;
            for (auto& q : p) {
                const double th = r.uniform(-1, 1) * tiny, ph = r.uniform(0, 2 * M_PI);
                q = jitter(r, Point3{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                     std::cos(th)});
            }
            if (r.below(2)) p[static_cast<std::size_t>(r.below(5))] = {0, 0, -1};
            note(ts, lib(p) != reference(p), coordinate_bits(&p[0].x, 15), 5,
                 cmbg::detail::kExactBitsInsphere);
        }
    }
    for (const Tally* t : {&t2, &tc, &t3, &ts}) {
        CHECK(t->bad == 0);
        CHECK(t->beyond_old > 4 * kPropertyCases / 4);          // the old failure range
        CHECK(t->beyond_expansions > 4 * kPropertyCases / 40);  // the big-integer path
    }
}

TEST_CASE("exact stage: the exact-difference path and the general path, at the path's limits") {
    // The exact stage takes a short path when every difference to the last
    // point is an exact double of magnitude within [2^-L, 2^L] (predicates.cpp,
    // L = 450 / 200 / 300 for orient2d / incircle / orient3d). Points around
    // (1.5, 1.5, 1.5) have exact differences (Sterbenz), on a dyadic grid with
    // the fourth exactly on the others' plane; the same shapes moved next to
    // the origin and scaled by 0.3 (coordinates of both signs and full
    // mantissas) mostly not; everything scaled by 2^k with k across the
    // limits. Every sign must be the reference's, both paths must be taken.
    Rng r(0x020e);
    auto exact_diff = [](double x, double y) {
        const double t = x - y, bv = x - t, av = t + bv;
        return (x - av) + (bv - y) == 0.0;
    };
    auto in_range = [](double d, int lim) {
        return d == 0.0 || (std::fabs(d) <= std::ldexp(1.0, lim) && std::fabs(d) >= std::ldexp(1.0, -lim));
    };
    int fast[3] = {0, 0, 0}, general[3] = {0, 0, 0}, bad[3] = {0, 0, 0}, zeros[3] = {0, 0, 0};
    for (int i = 0; i < 8 * kPropertyCases; ++i) {
        const unsigned mode = static_cast<unsigned>(r.below(3));  // 0 grid, 1 jittered, 2 near the origin
        const int k = static_cast<int>(r.below(801)) - 400;
        auto place = [&](double v) { return std::ldexp(mode == 2 ? (v - 1.5) * 0.3 : v, k); };
        auto coordinate = [&]() {
            return mode == 0 ? 1.5 + std::ldexp(static_cast<double>(r.below(513)) - 256.0, -10)
                             : 1.5 + r.uniform(-0.25, 0.25);
        };
        Point3 q[4];
        for (int j = 0; j < 3; ++j) q[j] = Point3{coordinate(), coordinate(), coordinate()};
        if (mode != 0)
            for (int j = 0; j < 3; ++j) q[j] = jitter(r, q[j]);
        // the fourth on the plane of the first three (exactly so on the grid)
        const double s = std::ldexp(static_cast<double>(r.below(9)), -3);
        const double t = std::ldexp(static_cast<double>(r.below(9)), -3);
        q[3] = Point3{q[0].x + s * (q[1].x - q[0].x) + t * (q[2].x - q[0].x),
                      q[0].y + s * (q[1].y - q[0].y) + t * (q[2].y - q[0].y),
                      q[0].z + s * (q[1].z - q[0].z) + t * (q[2].z - q[0].z)};
        if (mode != 0 && r.below(2)) q[3] = jitter(r, q[3]);
        for (Point3& p : q) p = {place(p.x), place(p.y), place(p.z)};
        auto tally = [&](int kind, bool took_fast, int got, int want) {
            (took_fast ? fast : general)[kind] += 1;
            bad[kind] += got != want;
            zeros[kind] += want == 0;
        };
        {  // orient2d of the xy of the first two and the last (on the line of
           // the first two when t = 0)
            const Point2 a{q[0].x, q[0].y}, b{q[1].x, q[1].y}, c{q[3].x, q[3].y};
            const bool f = exact_diff(a.x, c.x) && exact_diff(a.y, c.y) && exact_diff(b.x, c.x) &&
                           exact_diff(b.y, c.y) && in_range(a.x - c.x, 450) && in_range(a.y - c.y, 450) &&
                           in_range(b.x - c.x, 450) && in_range(b.y - c.y, 450);
            tally(0, f, to_int(cmbg::detail::orient2d_exact(a, b, c)), ref::orient2d(a, b, c));
        }
        {  // incircle of four xy points
            const Point2 p4[4] = {{q[0].x, q[0].y}, {q[1].x, q[1].y}, {q[2].x, q[2].y}, {q[3].x, q[3].y}};
            bool f = true;
            for (int j = 0; j < 3; ++j)
                f = f && exact_diff(p4[j].x, p4[3].x) && exact_diff(p4[j].y, p4[3].y) &&
                    in_range(p4[j].x - p4[3].x, 200) && in_range(p4[j].y - p4[3].y, 200);
            tally(1, f, to_int(cmbg::detail::incircle_exact(p4[0], p4[1], p4[2], p4[3])),
                  ref::incircle(p4[0], p4[1], p4[2], p4[3]));
        }
        {
            bool f = true;
            for (int j = 0; j < 3; ++j)
                for (double Point3::*m : {&Point3::x, &Point3::y, &Point3::z})
                    f = f && exact_diff(q[j].*m, q[3].*m) && in_range(q[j].*m - q[3].*m, 300);
            tally(2, f, to_int(cmbg::detail::orient3d_exact(q[0], q[1], q[2], q[3])),
                  ref::orient3d(q[0], q[1], q[2], q[3]));
        }
    }
    for (int kind = 0; kind < 3; ++kind) {
        CAPTURE(kind);
        CHECK(bad[kind] == 0);
        CHECK(fast[kind] > kPropertyCases);
        CHECK(general[kind] > kPropertyCases);
        CHECK(zeros[kind] > kPropertyCases / 8);
    }
}

TEST_CASE("regression: the filter does not trust underflowed products times huge factors") {
    // Shewchuk's error bounds assume no underflow. Here b.x*c.y and c.x*b.y
    // are subnormal (2.51 and 2.49 units of 2^-1074, rounded to 3 and 2);
    // multiplied by a.z = 2^500 their rounding error (1 unit) outweighs the
    // competing exact term b.z*(-c.y) = -2^-575, so the filtered determinant
    // is +2^-575 while the exact one is 2^500 * 0.02 * 2^-1074 - 2^-575 < 0.
    // The filter used to certify the wrong sign (Positive).
    const double u = 0x1p-537;
    const Point3 a{1, 0, 0x1p500}, b{2.51 * u, 2.49 * u, 0x1p-38}, c{u, u, 0}, d{0, 0, 0};
    CHECK(naive_orient3d(a, b, c, d) == 1);
    CHECK(ref::orient3d(a, b, c, d) == -1);
    CHECK(cmbg::orient3d(a, b, c, d) == Sign::Negative);

    // The same mechanism at random: one point far away, the others within
    // ~2^-530 of the query point (products of their differences subnormal),
    // z-offsets of all magnitudes competing. insphere used to fail on ~9% of these.
    Rng r(0x020c);
    int bad = 0;
    for (int i = 0; i < 4 * kPropertyCases; ++i) {
        const double tiny = std::ldexp(1.0, -530 - r.below(15));
        auto near = [&] { return tiny * r.uniform(-3, 3); };
        auto anyz = [&] { return std::ldexp(r.uniform(-1, 1), -r.below(600)); };
        const double far2 = std::ldexp(1.0, 200 + r.below(100));
        const double far3 = std::ldexp(1.0, 100 + r.below(200));
        const Point2 o2{0, 0};
        const Quad2 q2{Point2{far2 * r.uniform(-1, 1), far2 * r.uniform(-1, 1)}, Point2{near(), near()},
                       Point2{near() + anyz(), near()}, o2};
        const Tri2 t2{Point2{far2, near()}, Point2{near(), near()}, o2};
        const Quad3 q3{Point3{far3, near(), far3 * r.uniform(-1, 1)}, Point3{near(), near(), anyz()},
                       Point3{near(), near(), anyz()}, Point3{0, 0, 0}};
        const Quint3 q5{Point3{far3 * r.uniform(-1, 1), far3 * r.uniform(-1, 1), far3 * r.uniform(-1, 1)},
                        Point3{near(), near(), anyz()}, Point3{near(), near(), anyz()},
                        Point3{near(), near(), anyz()}, Point3{0, 0, 0}};
        bad += lib(t2) != reference(t2);
        bad += lib(q2) != reference(q2);
        bad += lib(q3) != reference(q3);
        bad += lib(q5) != reference(q5);
    }
    CHECK(bad == 0);
}

}  // TEST_SUITE("predicates")
