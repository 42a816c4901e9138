#pragma once
// The heavy templates for Scalar = double, compiled once instead of in every translation unit.
//
// Header-only use needs nothing of this. A project that compiles many translation units against
// vereshchagin can link the optional target vereshchagin::precompiled (CMake option
// VERESHCHAGIN_BUILD_PRECOMPILED) and include this header: the `extern template` declarations below
// then stop each translation unit from instantiating the algorithms, the model builder, the solver
// with each policy and the singularity report for double; the library holds them, compiled once.
// The test suite does the same with its own copy, built with the tests' flags.

#include "vereshchagin/vereshchagin.hpp"

// PREFIX is `extern template` (declarations, here) or `template` (the definitions, in
// src/precompiled/*.cpp: one translation unit per group, so that they compile in parallel; a
// definition may follow the declaration in the same file).
#define VERESHCHAGIN_MODEL_AND_ALGORITHMS_FOR_DOUBLE(PREFIX)                                                             \
  PREFIX class ModelBuilder<double>;                                                                                   \
  PREFIX Model<double> randomModel<double>(const RandomModelOptions&, std::uint32_t);                                  \
  PREFIX Model<double> extractChain<double>(const Model<double>&, const std::string&, const std::string&,             \
                                            const BuildOptions&);                                                      \
  PREFIX Model<double> extractSubtree<double>(const Model<double>&, const std::string&, const BuildOptions&);          \
  PREFIX Status forwardKinematics<double>(const Model<double>&, Workspace<double>&, const ConstVectorRef<double>&);    \
  PREFIX Status forwardKinematics<double>(const Model<double>&, Workspace<double>&, const ConstVectorRef<double>&,     \
                                          const ConstVectorRef<double>&);                                              \
  PREFIX Status forwardKinematics<double>(const Model<double>&, Workspace<double>&, const ConstVectorRef<double>&,     \
                                          const ConstVectorRef<double>&, const ConstVectorRef<double>&);               \
  PREFIX Status linkJacobian<double>(const Model<double>&, const Workspace<double>&, LinkIndex, ReferenceFrame,        \
                                     MatrixRef<double>);                                                               \
  PREFIX Status linkJacobianDotTimesQd<double>(const Model<double>&, const Workspace<double>&, LinkIndex,             \
                                               ReferenceFrame, Motion<double>&);                                       \
  PREFIX Status rnea<double>(const Model<double>&, Workspace<double>&, const ConstVectorRef<double>&,                  \
                             const ConstVectorRef<double>&, const ConstVectorRef<double>&, const Vector3<double>&,     \
                             const LinkWrenches<double>&, VectorRef<double>);                                          \
  PREFIX Status rnea<double>(const Model<double>&, Workspace<double>&, const ConstVectorRef<double>&,                  \
                             const ConstVectorRef<double>&, const ConstVectorRef<double>&, const Vector3<double>&,     \
                             VectorRef<double>);                                                                       \
  PREFIX Status aba<double>(const Model<double>&, Workspace<double>&, const ConstVectorRef<double>&,                   \
                            const ConstVectorRef<double>&, const ConstVectorRef<double>&, const Vector3<double>&,      \
                            VectorRef<double>);                                                                        \
  PREFIX Status crba<double>(const Model<double>&, Workspace<double>&, const ConstVectorRef<double>&,                  \
                             MatrixRef<double>);                                                                       \
  PREFIX Status aba<double>(const Model<double>&, Workspace<double>&, const ConstVectorRef<double>&,                   \
                            const ConstVectorRef<double>&, const ConstVectorRef<double>&, const Vector3<double>&,      \
                            const LinkWrenches<double>&, VectorRef<double>);

/// What every policy and every report share.
#define VERESHCHAGIN_POLICY_CORE_FOR_DOUBLE(PREFIX)                                                                      \
  PREFIX class detail::CouplingCore<double, Eigen::Dynamic>;                                                           \
  PREFIX VectorX<double> detail::descendingEigenvalues<double>(const MatrixX<double>&);                                \
  PREFIX int detail::scaledRank<double>(const MatrixX<double>&, const CouplingThresholds<double>&);                    \
  PREFIX MatrixX<double> detail::orthonormalSpan<double>(const MatrixX<double>&, const double&);                       \
  PREFIX std::vector<LostWrench<double>> detail::lostWrenches<double>(const MatrixX<double>&,                          \
                                                                      const AccelerationConstraints<double>&);         \
  PREFIX std::vector<LostOnSet<double>> detail::lostBySet<double>(const MatrixX<double>&,                              \
                                                                  const AccelerationConstraints<double>&);

/// The solver with one policy and its report.
#define VERESHCHAGIN_SOLVER_FOR_DOUBLE(PREFIX, POLICY)                                                                   \
  PREFIX class HybridDynamics<double, POLICY>;                                                                         \
  PREFIX SingularityReport<double> singularityReport<double, POLICY>(const HybridDynamics<double, POLICY>&,           \
                                                                     const AccelerationConstraints<double>&);

namespace vereshchagin {
VERESHCHAGIN_MODEL_AND_ALGORITHMS_FOR_DOUBLE(extern template)
VERESHCHAGIN_POLICY_CORE_FOR_DOUBLE(extern template)
VERESHCHAGIN_SOLVER_FOR_DOUBLE(extern template, Svd<double>)
VERESHCHAGIN_SOLVER_FOR_DOUBLE(extern template, LdltRankOne<double>)
VERESHCHAGIN_SOLVER_FOR_DOUBLE(extern template, Rrqr<double>)
}  // namespace vereshchagin
