#pragma once
// Cartesian acceleration constraints Aᵀ a = b on a link: the input of the hybrid-dynamics solver.

#include <vector>

#include "vereshchagin/model/index.hpp"
#include "vereshchagin/model/reference_frame.hpp"
#include "vereshchagin/spatial/types.hpp"

namespace vereshchagin {

/// One constraint set on one link: m_k rows directions[:, j] · a = b[j], where a is the TRUE
/// acceleration of `link` (gravity is a force, not an acceleration) written in `frame`, spatial or
/// classical (`kind`; angular rows are the same in both). The columns of `directions` are unit
/// constraint forces [f; n]; the wrench the constraint exerts on the link is −directions · ν.
template <typename Scalar>
struct AccelerationConstraint {
  LinkIndex link;
  ReferenceFrame frame = ReferenceFrame::Base;
  AccelerationKind kind = AccelerationKind::Spatial;
  Matrix6X<Scalar> directions;           ///< 6 × m_k, [linear; angular] rows
  VectorX<Scalar> acceleration_energy;   ///< b, m_k entries
};

template <typename Scalar>
using AccelerationConstraints = std::vector<AccelerationConstraint<Scalar>>;

/// Total number of constraint rows.
template <typename Scalar>
int constraintRowCount(const AccelerationConstraints<Scalar>& sets) {
  int m = 0;
  for (const auto& s : sets) m += static_cast<int>(s.directions.cols());
  return m;
}

}  // namespace vereshchagin
