#pragma once
// Independent reference formulas for the spatial tests, written from the textbook and not from the
// headers under test. Featherstone (RBDA, 2008) orders 6-vectors [angular; linear]; we write his
// formulas in his order and permute to ours ([linear; angular]) with the swap P = [0 1; 1 0]
// (P = P⁻¹ = Pᵀ), so a row-order mistake in either place shows up as a mismatch.

#include <Eigen/Core>

namespace vereshchagin::test::ref {

template <typename S> using V3 = Eigen::Matrix<S, 3, 1>;
template <typename S> using M3 = Eigen::Matrix<S, 3, 3>;
template <typename S> using V6 = Eigen::Matrix<S, 6, 1>;
template <typename S> using M6 = Eigen::Matrix<S, 6, 6>;

/// [a]×, built column by column as a × e_i (not from the library's skew()).
template <typename S>
M3<S> crossMatrix(const V3<S>& a) {
  M3<S> m;
  for (int i = 0; i < 3; ++i) m.col(i) = a.cross(V3<S>::Unit(i));
  return m;
}

/// [u; w] from two 3-vectors.
template <typename S>
V6<S> stack(const V3<S>& top, const V3<S>& bottom) {
  V6<S> v;
  v.template head<3>() = top;
  v.template tail<3>() = bottom;
  return v;
}

/// The 6×6 block matrix [a b; c d].
template <typename S>
M6<S> blocks(const M3<S>& a, const M3<S>& b, const M3<S>& c, const M3<S>& d) {
  M6<S> m;
  m.template block<3, 3>(0, 0) = a;
  m.template block<3, 3>(0, 3) = b;
  m.template block<3, 3>(3, 0) = c;
  m.template block<3, 3>(3, 3) = d;
  return m;
}

/// The swap P between [angular; linear] and [linear; angular].
template <typename S>
M6<S> swapHalves() {
  const M3<S> z = M3<S>::Zero(), i = M3<S>::Identity();
  return blocks<S>(z, i, i, z);
}
/// A 6×6 operator written in Featherstone's order, re-expressed in ours: P M P.
template <typename S>
M6<S> fromFeatherstoneOrder(const M6<S>& m) {
  return swapHalves<S>() * m * swapHalves<S>();
}

// ---- Featherstone's formulas, [angular; linear] order -------------------------------------------

/// crm(v) for v = [ω; v_O]: [ω× 0; v_O× ω×] (RBDA eq. 2.31).
template <typename S>
M6<S> featherstoneCrm(const V3<S>& angular, const V3<S>& linear) {
  return blocks<S>(crossMatrix(angular), M3<S>::Zero(), crossMatrix(linear), crossMatrix(angular));
}
/// crf(v) = −crm(v)ᵀ (RBDA eq. 2.32).
template <typename S>
M6<S> featherstoneCrf(const V3<S>& angular, const V3<S>& linear) {
  return -featherstoneCrm(angular, linear).transpose();
}
/// ᴮX_A = [E 0; −E r× E] with E = ᴮR_A (A coordinates → B coordinates) and r the origin of B in A
/// coordinates (RBDA eq. 2.24, "plx").
template <typename S>
M6<S> featherstonePlx(const M3<S>& e, const V3<S>& r) {
  return blocks<S>(e, M3<S>::Zero(), -e * crossMatrix(r), e);
}
/// mcI(m, c, I_c) = [I_c + m c× c×ᵀ, m c×; m c×ᵀ, m 1] (RBDA eq. 2.63).
template <typename S>
M6<S> featherstoneMcI(const S& m, const V3<S>& c, const M3<S>& ic) {
  const M3<S> cx = crossMatrix(c);
  return blocks<S>(M3<S>(ic + m * cx * cx.transpose()), M3<S>(m * cx), M3<S>(m * cx.transpose()),
                   M3<S>(m * M3<S>::Identity()));
}

// ---- The same objects written directly in our order and pose convention -------------------------

/// crm in [linear; angular] order: [ω× v×; 0 ω×].
template <typename S>
M6<S> crm(const V3<S>& linear, const V3<S>& angular) {
  return blocks<S>(crossMatrix(angular), crossMatrix(linear), M3<S>::Zero(), crossMatrix(angular));
}
/// X_AB for the pose R_AB, p_AB (axes and origin of B in A): [R, [p]×R; 0, R].
template <typename S>
M6<S> motionTransform(const M3<S>& r_ab, const V3<S>& p_ab) {
  return blocks<S>(r_ab, M3<S>(crossMatrix(p_ab) * r_ab), M3<S>::Zero(), r_ab);
}
/// X*_AB for the pose R_AB, p_AB: [R, 0; [p]×R, R].
template <typename S>
M6<S> forceTransform(const M3<S>& r_ab, const V3<S>& p_ab) {
  return blocks<S>(r_ab, M3<S>::Zero(), M3<S>(crossMatrix(p_ab) * r_ab), r_ab);
}
/// X_AB via Featherstone: ᴬX_B = plx(E = R_AB, r = origin of A in B = −R_ABᵀ p_AB), then permuted.
template <typename S>
M6<S> motionTransformViaFeatherstone(const M3<S>& r_ab, const V3<S>& p_ab) {
  return fromFeatherstoneOrder<S>(featherstonePlx<S>(r_ab, V3<S>(-r_ab.transpose() * p_ab)));
}
/// Spatial inertia about the frame origin: [m 1, m c×ᵀ; m c×, I_c + m c× c×ᵀ].
template <typename S>
M6<S> spatialInertia(const S& m, const V3<S>& c, const M3<S>& ic) {
  const M3<S> cx = crossMatrix(c);
  return blocks<S>(M3<S>(m * M3<S>::Identity()), M3<S>(m * cx.transpose()), M3<S>(m * cx),
                   M3<S>(ic + m * cx * cx.transpose()));
}
/// Parallel-axis theorem in its textbook form: I_O = I_c + m (|c|² 1 − c cᵀ).
template <typename S>
M3<S> parallelAxis(const S& m, const V3<S>& c, const M3<S>& ic) {
  return ic + m * (c.squaredNorm() * M3<S>::Identity() - c * c.transpose());
}

}  // namespace vereshchagin::test::ref
