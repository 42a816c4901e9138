// Joint kinds (model/joint_kind.hpp): every coordinate axis ±x, ±y, ±z is recognised, any other axis
// keeps the general kind, and the kind's displacement equals the general formula's to rounding, for
// rotations and shifts, in both signs. The sweeps' other specialisation (U as one column of I^A) is
// covered end to end: the KUKA (coordinate axes) against KDL and the dense oracle, random models
// (general axes) against the oracle.

#include <cmath>

#include <gtest/gtest.h>

#include "vereshchagin/model/joint_kind.hpp"

namespace vereshchagin {
namespace {

Transform<double> somePlacement(int seed) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3 + seed, -0.7, 0.5).normalized();
  return Transform<double>(rotationAxisAngle(axis, 0.9 + 0.1 * seed), Eigen::Vector3d(0.1, -0.2, 0.3 * seed));
}

TEST(JointKind, CoordinateAxesAreRecognisedInBothSignsAndOthersAreGeneral) {
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d axis = sign * Eigen::Vector3d::Unit(k);
      EXPECT_EQ(jointKindOf(JointType::Revolute, axis), static_cast<JointKind>(k));
      EXPECT_EQ(jointKindOf(JointType::Continuous, axis), static_cast<JointKind>(k));
      EXPECT_EQ(jointKindOf(JointType::Prismatic, axis), static_cast<JointKind>(3 + k));
      EXPECT_EQ(jointKindAxis(jointKindOf(JointType::Revolute, axis)), k);
      EXPECT_EQ(jointKindSubspaceIndex(jointKindOf(JointType::Revolute, axis)), 3 + k);
      EXPECT_EQ(jointKindSubspaceIndex(jointKindOf(JointType::Prismatic, axis)), k);
    }
  const Eigen::Vector3d tilted = Eigen::Vector3d(0.0, 0.6, 0.8);
  EXPECT_EQ(jointKindOf(JointType::Revolute, tilted), JointKind::RevoluteAxis);
  EXPECT_EQ(jointKindOf(JointType::Prismatic, tilted), JointKind::PrismaticAxis);
  EXPECT_EQ(jointKindSubspaceIndex(JointKind::RevoluteAxis), -1);
  // Nearly but not exactly a coordinate axis: the general formulas, which are exact for any axis.
  EXPECT_EQ(jointKindOf(JointType::Revolute, Eigen::Vector3d(1e-12, 0.0, 1.0).normalized()), JointKind::RevoluteAxis);
}

TEST(JointKind, DisplacementEqualsTheGeneralFormula) {
  for (JointType type : {JointType::Revolute, JointType::Prismatic})
    for (int k = 0; k < 3; ++k)
      for (double sign : {1.0, -1.0})
        for (double q : {-2.7, -0.4, 0.0, 1.3, 3.1}) {
          const Eigen::Vector3d axis = sign * Eigen::Vector3d::Unit(k);
          const Transform<double> placement = somePlacement(k);
          const JointKind kind = jointKindOf(type, axis);
          ASSERT_NE(jointKindAxis(kind), -1);
          const Transform<double> special = displacedPlacement(placement, kind, axis, q);
          const Transform<double> general = displacedPlacement(placement, type, axis, q);
          EXPECT_LE((special.rotation() - general.rotation()).cwiseAbs().maxCoeff(), 4e-16)
              << jointTypeName(type) << " axis " << axis.transpose() << " q " << q;
          EXPECT_LE((special.translation() - general.translation()).cwiseAbs().maxCoeff(), 4e-16)
              << jointTypeName(type) << " axis " << axis.transpose() << " q " << q;
          // And it moved: a rotation turns the columns other than k, a shift moves the origin along column k.
          if (q != 0.0) {
            EXPECT_FALSE(special.isApprox(placement, 1e-9));
          }
        }
}

TEST(JointKind, GeneralAxesUseTheGeneralFormula) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.0, -0.6, 0.8);
  const Transform<double> placement = somePlacement(1);
  for (JointType type : {JointType::Revolute, JointType::Prismatic}) {
    const Transform<double> a = displacedPlacement(placement, jointKindOf(type, axis), axis, 0.7);
    const Transform<double> b = displacedPlacement(placement, type, axis, 0.7);
    EXPECT_EQ(a.rotation(), b.rotation());
    EXPECT_EQ(a.translation(), b.translation());
  }
}

}  // namespace
}  // namespace vereshchagin
