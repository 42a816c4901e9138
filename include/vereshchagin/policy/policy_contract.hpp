#pragma once
// The contract every coupling-matrix policy meets, checked at compile time.
//
// A policy P for scalar type S provides:
//   using Scalar = S;
//   void resize(int m);                          set-up: allocate for m constraint rows (may allocate)
//   void reset();                                start a new matrix: L = 0
//   void addRankOne(const VectorX<S>& w, S d, int begin, int count);
//                                                L += w wᵀ / d, with w zero outside [begin, begin+count)
//   void finish();                               factor L, decide the rank (unit-scaled, relative)
//   void solve(const VectorX<S>& r, VectorX<S>& nu);   ν = (P L P)⁺ r (see coupling_common.hpp)
//   int rank() const;  CouplingStatus status() const;
//   lostDirections() const;                      orthonormal basis of the lost directions (m × (m − rank))
//   void reconstruct(MatrixX<S>& l) const;       L itself, for diagnostics and tests (may be slow)
// reset/addRankOne/finish/solve never allocate and never throw once resize(m) has run.

#include <type_traits>
#include <utility>

#include "vereshchagin/policy/coupling_common.hpp"

namespace vereshchagin {
namespace detail {

template <typename P, typename = void>
struct IsCouplingPolicy : std::false_type {};

template <typename P>
struct IsCouplingPolicy<
    P, std::void_t<typename P::Scalar,
                   decltype(std::declval<P&>().resize(0)),
                   decltype(std::declval<P&>().reset()),
                   decltype(std::declval<P&>().addRankOne(std::declval<const VectorX<typename P::Scalar>&>(),
                                                          std::declval<typename P::Scalar>(), 0, 0)),
                   decltype(std::declval<P&>().finish()),
                   decltype(std::declval<P&>().solve(std::declval<const VectorX<typename P::Scalar>&>(),
                                                     std::declval<VectorX<typename P::Scalar>&>())),
                   decltype(std::declval<const P&>().rank()),
                   decltype(std::declval<const P&>().status()),
                   decltype(std::declval<const P&>().lostDirections()),
                   decltype(std::declval<const P&>().reconstruct(std::declval<MatrixX<typename P::Scalar>&>()))>>
    : std::true_type {};

}  // namespace detail
}  // namespace vereshchagin
