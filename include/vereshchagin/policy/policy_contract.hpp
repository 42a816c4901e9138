#pragma once
// The contract every coupling-matrix policy meets, checked at compile time member by member, so that
// the error names what is missing. docs/solver.md ("Writing a policy") explains each member.
//
// A policy P provides:
//   using Scalar = …;  static constexpr int MaxRows;   (Eigen::Dynamic or the largest row count)
//   using Vector = Eigen::Matrix<Scalar, Dynamic, 1, 0, MaxRows, 1>;       ν, r, scaling
//   using Matrix = Eigen::Matrix<Scalar, Dynamic, Dynamic, 0, MaxRows, MaxRows>;
//   void resize(int m);                      set-up: storage for m rows (may allocate; throws
//                                            std::invalid_argument for m < 0 or m > MaxRows)
//   void setZero();                          start a new matrix: L = 0
//   void rankUpdate(const Eigen::Ref<const VectorX<Scalar>>& w, Scalar sigma, int begin);
//                                            L += σ w wᵀ on the rows [begin, begin + w.size()), which
//                                            must lie in [0, m) (asserted). σ > 0 and a finite w keep L
//                                            positive semidefinite; with anything else the factor is
//                                            unspecified (the solver passes 1/D first and reports a
//                                            D ≤ 0 as IndefiniteMassMatrix, discarding it)
//   void compute();                          factor L, decide rank and status (unit-scaled, relative)
//   void solve(const Vector& r, Vector& nu); ν = (P L P)⁺ r (see coupling_policy_base.hpp); r has m entries
//   int rank() const;  CouplingStatus info() const;
//   lostCombinations() const;                orthonormal basis of the lost combinations (m × (m − rank))
//   const Vector& scaling() const;           the unit scaling S
//   thresholds() const; setThresholds(const CouplingThresholds<Scalar>&);
//   void reconstructedMatrix(Matrix& l) const;    L itself, for diagnostics and tests (may be slow)
// setZero, rankUpdate, compute and solve never allocate and never throw once resize(m) has run.
// Deriving from CouplingPolicyBase provides everything but resize, setZero, rankUpdate, compute and
// two private hooks (solveFullRank, reconstruct).

#include <type_traits>
#include <utility>

#include "vereshchagin/policy/coupling_policy_base.hpp"

namespace vereshchagin {
namespace detail {

// One trait per member (std::void_t detection).
#define VERESHCHAGIN_POLICY_TRAIT(Name, ...)                                    \
  template <typename P, typename = void>                                        \
  struct Name : std::false_type {};                                             \
  template <typename P>                                                         \
  struct Name<P, std::void_t<__VA_ARGS__>> : std::true_type {};

VERESHCHAGIN_POLICY_TRAIT(PolicyHasTypes, typename P::Scalar, typename P::Vector, typename P::Matrix,
                          decltype(P::MaxRows))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasResize, decltype(std::declval<P&>().resize(0)))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasSetZero, decltype(std::declval<P&>().setZero()))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasRankUpdate,
                          decltype(std::declval<P&>().rankUpdate(
                              std::declval<const Eigen::Ref<const VectorX<typename P::Scalar>>&>(),
                              std::declval<typename P::Scalar>(), 0)))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasCompute, decltype(std::declval<P&>().compute()))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasSolve, decltype(std::declval<P&>().solve(std::declval<const typename P::Vector&>(),
                                                                              std::declval<typename P::Vector&>())))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasRank, decltype(std::declval<const P&>().rank()))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasInfo, decltype(std::declval<const P&>().info()))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasLostCombinations, decltype(std::declval<const P&>().lostCombinations()))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasScaling, decltype(std::declval<const P&>().scaling()))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasThresholds, decltype(std::declval<const P&>().thresholds()),
                          decltype(std::declval<P&>().setThresholds(
                              std::declval<const CouplingThresholds<typename P::Scalar>&>())))
VERESHCHAGIN_POLICY_TRAIT(PolicyHasReconstructedMatrix,
                          decltype(std::declval<const P&>().reconstructedMatrix(std::declval<typename P::Matrix&>())))
#undef VERESHCHAGIN_POLICY_TRAIT

/// True when P meets the whole contract.
template <typename P>
struct IsCouplingPolicy
    : std::integral_constant<bool, PolicyHasTypes<P>::value && PolicyHasResize<P>::value &&
                                       PolicyHasSetZero<P>::value && PolicyHasRankUpdate<P>::value &&
                                       PolicyHasCompute<P>::value && PolicyHasSolve<P>::value &&
                                       PolicyHasRank<P>::value && PolicyHasInfo<P>::value &&
                                       PolicyHasLostCombinations<P>::value && PolicyHasScaling<P>::value &&
                                       PolicyHasThresholds<P>::value && PolicyHasReconstructedMatrix<P>::value> {};

/// Fails compilation with a message naming the first missing member (the solver calls it).
template <typename P>
constexpr bool checkCouplingPolicy() {
  static_assert(PolicyHasTypes<P>::value,
                "coupling policy: needs the types Scalar, Vector, Matrix and the constant MaxRows "
                "(see vereshchagin/policy/policy_contract.hpp)");
  if constexpr (PolicyHasTypes<P>::value) {
    static_assert(PolicyHasResize<P>::value, "coupling policy: missing void resize(int m)");
    static_assert(PolicyHasSetZero<P>::value, "coupling policy: missing void setZero()");
    static_assert(PolicyHasRankUpdate<P>::value,
                  "coupling policy: missing void rankUpdate(const Eigen::Ref<const VectorX<Scalar>>& w, Scalar "
                  "sigma, int begin)");
    static_assert(PolicyHasCompute<P>::value, "coupling policy: missing void compute()");
    static_assert(PolicyHasSolve<P>::value, "coupling policy: missing void solve(const Vector& r, Vector& nu)");
    static_assert(PolicyHasRank<P>::value, "coupling policy: missing int rank() const");
    static_assert(PolicyHasInfo<P>::value, "coupling policy: missing CouplingStatus info() const");
    static_assert(PolicyHasLostCombinations<P>::value, "coupling policy: missing lostCombinations() const");
    static_assert(PolicyHasScaling<P>::value, "coupling policy: missing const Vector& scaling() const");
    static_assert(PolicyHasThresholds<P>::value,
                  "coupling policy: missing thresholds() const and setThresholds(const CouplingThresholds<Scalar>&)");
    static_assert(PolicyHasReconstructedMatrix<P>::value,
                  "coupling policy: missing void reconstructedMatrix(Matrix& l) const");
  }
  return true;
}

}  // namespace detail
}  // namespace vereshchagin
