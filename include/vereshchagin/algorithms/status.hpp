#pragma once
// What a real-time call returns: success, or which input was wrong and where — without allocating.
// Every algorithm (forwardKinematics, rnea, crba, aba, the Jacobians) and HybridDynamics::compute
// check their arguments first (sizes, finiteness, link indices, the workspace) and compute nothing
// when a check fails. describe(status) turns a Status into a sentence for messages (it allocates).

#include <cstdint>
#include <string>

namespace vereshchagin {

/// How far a quaternion in q may be from unit norm (|‖q‖ − 1|). Within it, the algorithms divide by
/// the norm; beyond it, the call fails with InputError::NonUnitQuaternion. Nothing else is normalised.
constexpr double kQuaternionNormTolerance = 1e-6;

enum class InputError : std::uint8_t {
  None,
  WorkspaceMismatch,       ///< the Workspace was sized for a model of another topology
  ConfigurationSize,       ///< q has the wrong length
  VelocitySize,            ///< q̇ has the wrong length
  AccelerationSize,        ///< q̈ has the wrong length
  TorqueSize,              ///< τ has the wrong length
  OutputSize,              ///< the output vector or matrix has the wrong size
  NonFiniteConfiguration,  ///< q has a NaN or infinite entry (row = which)
  /// A quaternion in q (free-flyer or spherical joint) is not of unit norm within
  /// kQuaternionNormTolerance; row = its first entry (qw) in q.
  NonUnitQuaternion,
  NonFiniteVelocity,       ///< q̇ likewise
  NonFiniteAcceleration,   ///< q̈ likewise
  NonFiniteTorque,         ///< τ likewise
  NonFiniteGravity,        ///< the gravity vector likewise
  LinkOutOfRange,          ///< a link index past the end (item = which wrench or set, −1 for an argument)
  NonFiniteWrench,         ///< item = which external wrench
  ConstraintRowCount,      ///< the constraint sets' rows do not add up to the solver's row count
  ConstraintShape,         ///< item = set: no rows, or b's length differs from the number of directions
  NonFiniteConstraint,     ///< item = set, row = row: a direction or b entry is NaN or infinite
  /// item = body: its articulated inertia D is not positive, so the mass matrix is not positive
  /// definite (models built with non-physical inertias, or whose joints repeat one another's motion
  /// with nothing of mass between them, such as two coaxial joints around a massless link); nothing
  /// is output. Such a repetition leaves a D of rounding noise, of either sign: where it comes out
  /// positive the call succeeds with a q̈ of 1e15 and more (not detected; see docs/model.md).
  IndefiniteMassMatrix,
  /// The results overflowed (finite but extreme inputs); the outputs are not valid.
  NonFiniteResult,
  /// AutoDiff scalars: the inputs, or the inputs and the model's constants (which keep the derivative
  /// count of their first call), carry different numbers of derivatives (expected = the first count
  /// met, actual = the other; algorithms/derivative_counts.hpp).
  DerivativeSize,
  /// A ReferenceFrame or AccelerationKind that is none of the named values (an integer cast to the
  /// enum); item = which wrench or constraint set, −1 for an argument.
  UnknownFrame,
  /// integrate's dt is NaN or infinite.
  NonFiniteTimeStep,
  /// HybridDynamics: its policy holds another row count than the solver (`actual`, against `expected`
  /// = m), as after policy().resize(): the solver would read past the policy's matrices.
  PolicySize,
};

/// A short name for the error ("configuration size", ...).
inline const char* inputErrorName(InputError e) {
  switch (e) {
    case InputError::None: return "none";
    case InputError::WorkspaceMismatch: return "workspace built for another model";
    case InputError::ConfigurationSize: return "configuration (q) size";
    case InputError::VelocitySize: return "velocity (qd) size";
    case InputError::AccelerationSize: return "acceleration (qdd) size";
    case InputError::TorqueSize: return "torque (tau) size";
    case InputError::OutputSize: return "output size";
    case InputError::NonFiniteConfiguration: return "non-finite configuration (q)";
    case InputError::NonUnitQuaternion: return "quaternion in the configuration (q) is not of unit norm";
    case InputError::NonFiniteVelocity: return "non-finite velocity (qd)";
    case InputError::NonFiniteAcceleration: return "non-finite acceleration (qdd)";
    case InputError::NonFiniteTorque: return "non-finite torque (tau)";
    case InputError::NonFiniteGravity: return "non-finite gravity";
    case InputError::LinkOutOfRange: return "link index out of range";
    case InputError::NonFiniteWrench: return "non-finite external wrench";
    case InputError::ConstraintRowCount: return "constraint row count";
    case InputError::ConstraintShape: return "constraint set shape";
    case InputError::NonFiniteConstraint: return "non-finite constraint";
    case InputError::IndefiniteMassMatrix: return "mass matrix not positive definite (non-physical inertias?)";
    case InputError::NonFiniteResult: return "non-finite result (overflow)";
    case InputError::DerivativeSize:
      return "AutoDiff derivative count differs (from the model's first call or between inputs: one model and solver per count)";
    case InputError::UnknownFrame: return "unknown reference frame or acceleration kind (not one of the enum's values)";
    case InputError::NonFiniteTimeStep: return "non-finite time step (dt)";
    case InputError::PolicySize: return "the coupling policy was resized to another row count than the solver's";
  }
  return "?";
}

/// The outcome of a real-time call. `item` and `row` locate the offending entry (−1 when they do not
/// apply); `expected` and `actual` are the sizes for the size errors (rows, for OutputSize, whose
/// columns are `expected_cols` and `actual_cols`), and the link count and the index for LinkOutOfRange.
struct [[nodiscard]] Status {
  InputError error = InputError::None;
  int item = -1;
  int row = -1;
  int expected = -1;
  int actual = -1;
  int expected_cols = -1;
  int actual_cols = -1;

  constexpr bool ok() const noexcept { return error == InputError::None; }

  static constexpr Status success() noexcept { return Status{}; }
  static constexpr Status failure(InputError e, int item = -1, int row = -1, int expected = -1, int actual = -1) noexcept {
    return Status{e, item, row, expected, actual, -1, -1};
  }
};

/// The status as a sentence: "ok", "configuration (q) size: expected 7, got 5",
/// "non-finite constraint: set 1, row 2", ... (allocates; not for the real-time loop).
inline std::string describe(const Status& s) {
  if (s.ok()) return "ok";
  std::string text = inputErrorName(s.error);
  std::string where;
  auto add = [&where](const std::string& part) { where += (where.empty() ? "" : ", ") + part; };
  switch (s.error) {
    case InputError::ConstraintShape:
    case InputError::NonFiniteConstraint:
      if (s.item >= 0) add("set " + std::to_string(s.item));
      break;
    case InputError::NonFiniteWrench:
      if (s.item >= 0) add("wrench " + std::to_string(s.item));
      break;
    case InputError::UnknownFrame:
      if (s.item >= 0) add("entry " + std::to_string(s.item));
      break;
    case InputError::IndefiniteMassMatrix:
      if (s.item >= 0) add("body " + std::to_string(s.item));
      break;
    case InputError::LinkOutOfRange:
      if (s.item >= 0) add("entry " + std::to_string(s.item));
      add("index " + std::to_string(s.actual) + ", the model has " + std::to_string(s.expected) + " links");
      break;
    default: break;
  }
  if (s.row >= 0) add((s.error == InputError::NonFiniteConstraint ? "row " : "entry ") + std::to_string(s.row));
  if (s.error == InputError::OutputSize && s.expected_cols >= 0)
    add("expected " + std::to_string(s.expected) + " x " + std::to_string(s.expected_cols) + ", got " +
        std::to_string(s.actual) + " x " + std::to_string(s.actual_cols));
  else if (s.error != InputError::LinkOutOfRange && s.expected >= 0)
    add("expected " + std::to_string(s.expected) + ", got " + std::to_string(s.actual));
  return where.empty() ? text : text + ": " + where;
}

}  // namespace vereshchagin
