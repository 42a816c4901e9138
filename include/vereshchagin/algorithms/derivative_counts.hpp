#pragma once
// AutoDiff scalars only: every call checks that the numbers it combines carry derivative vectors of one
// size. Eigen's AutoDiffScalar gives a number without derivatives the size of the first number it is
// combined with, in place, even inside a const Model (internal::make_coherent). After one call with N
// derivatives, the model's constants carry N, and an expression with another number of derivatives
// would mix two sizes: an assertion in Eigen, or reads past the end of a vector with NDEBUG. Such a call
// fails with InputError::DerivativeSize instead (use one model, workspace and solver per derivative
// size). For plain scalars every check here compiles to nothing.

#include <type_traits>

#include "vereshchagin/algorithms/status.hpp"
#include "vereshchagin/model/model.hpp"

namespace vereshchagin::detail {

/// The one nonzero derivative count of the numbers added, or the first other count met.
template <typename Scalar>
class DerivativeCounts {
 public:
  /// Starts from the model's constants: the count they took in earlier calls, if any.
  explicit DerivativeCounts(const Model<Scalar>& model) {
    for (BodyIndex i(0); i < model.dof(); ++i) {
      add(model.treePlacement(i).rotation());
      add(model.treePlacement(i).translation());
      const RigidBodyInertia<Scalar>& inertia = model.bodyInertia(i);
      add(inertia.mass());
      add(inertia.com());
      add(inertia.inertiaAboutCom());
      add(inertia.inertiaAboutOrigin());
      add(model.bodyJointAxis(i));
      add(model.motionSubspace(i).linear());
      add(model.motionSubspace(i).angular());
      add(model.rotorInertia(i));
    }
    for (LinkIndex l(0); l < model.linkCount(); ++l) {
      add(model.linkPlacement(l).rotation());
      add(model.linkPlacement(l).translation());
    }
  }

  void add(const Scalar& x) {
    const int k = derivativeCount(x);
    if (k == 0 || k == count_) return;
    if (count_ == 0)
      count_ = k;
    else
      other_ = k;
  }
  template <typename Derived>
  void add(const Eigen::DenseBase<Derived>& m) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) add(m.coeff(i, j));
  }

  /// DerivativeSize with expected = the first count met and actual = the other one.
  Status status() const {
    return other_ < 0 ? Status::success() : Status::failure(InputError::DerivativeSize, -1, -1, count_, other_);
  }

 private:
  int count_ = 0;
  int other_ = -1;
};

/// The model's constants and every given vector or matrix carry 0 or one common number of derivatives.
template <typename Scalar, typename... Inputs>
Status checkDerivativeCounts([[maybe_unused]] const Model<Scalar>& model, [[maybe_unused]] const Inputs&... inputs) {
  if constexpr (std::is_arithmetic<Scalar>::value) {
    return Status::success();
  } else {
    DerivativeCounts<Scalar> counts(model);
    (counts.add(inputs), ...);
    return counts.status();
  }
}

}  // namespace vereshchagin::detail
