// bg_lifted_filter_reference.hpp — the first evaluation of the slab
// builder's lifted insphere filter (session 3, one whole evaluation per five
// points), kept as the oracle of detail::LiftedSphereFilter
// (src/bg_internal.hpp), which computes the terms of four fixed points once:
// test_bg_predicates checks that both are certain on the same inputs and
// give the same sign there.
#pragma once

#include "../../src/bg_internal.hpp"

namespace cmbg::detail {

/// The filter of insphere(p[0], .., p[4]) on lifted points split 3 + 2
/// (the formula and bound in bg_internal.hpp): stores the sign and returns true when it
/// is certain, false when the exact stage must decide.
inline bool lifted_insphere_filter_reference(const Point3* const p[5], const LiftedInsphereCase& k,
                                             Sign& out) {
    const Point3& o = *p[k.pos[4]];
    const double ax = p[k.pos[0]]->x - o.x, ay = p[k.pos[0]]->y - o.y;
    const double bx = p[k.pos[1]]->x - o.x, by = p[k.pos[1]]->y - o.y;
    const double cx = p[k.pos[2]]->x - o.x, cy = p[k.pos[2]]->y - o.y;
    const double dx = p[k.pos[3]]->x - o.x, dy = p[k.pos[3]]->y - o.y;
    const double axby = ax * by, bxay = bx * ay;
    const double axcy = ax * cy, cxay = cx * ay;
    const double axdy = ax * dy, dxay = dx * ay;
    const double bxcy = bx * cy, cxby = cx * by;
    const double bxdy = bx * dy, dxby = dx * by;
    const double ab = axby - bxay, ac = axcy - cxay, ad = axdy - dxay;
    const double bc = bxcy - cxby, bd = bxdy - dxby;
    const double la = ax * ax + ay * ay, lb = bx * bx + by * by;
    const double lc = cx * cx + cy * cy, ld = dx * dx + dy * dy;
    const double det = ((ld - lc) * ab + lb * (ac - ad)) + la * (bd - bc);
    const double lab = la + lb;
    const double permanent = lab * (lc + ld) + 2.0 * (la * lb);
    const double mass = 1.0 + 3.0 * (lab + (lc + ld));
    Sign s;
    if (!filter_sign(det, permanent, kLiftedInsphereBound, mass, s)) return false;
    out = k.sign > 0 ? s : negate(s);
    return true;
}

}  // namespace cmbg::detail
