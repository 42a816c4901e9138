#pragma once
// The two relative thresholds every coupling policy decides ranks with, the optional damping, and the
// status a policy reports after compute().

namespace vereshchagin {

/// Relative thresholds on the eigenvalues of the unit-scaled coupling matrix L̃ = S⁻¹ L S⁻¹
/// (see policy/coupling_policy_base.hpp).
template <typename Scalar>
struct CouplingThresholds {
  /// λ̃ ≤ lost · λ̃_max: the direction is lost, dropped, never enforced.
  Scalar lost = Scalar(1e-11);
  /// λ̃ < near_singular · λ̃_max: the direction is kept, but the task is reported near singular.
  Scalar near_singular = Scalar(1e-6);
  /// Optional damped least squares instead of exact enforcement, on the unit-scaled L̃:
  /// ν = S⁻¹ (L̃² + μ²)⁻¹ L̃ S⁻¹ r with μ = near_singular · λ̃_max. Continuous and bounded through
  /// singularities, at the price of meeting each direction only to within (μ/λ̃)² of its row. Rank
  /// and status are reported as without damping.
  bool damped = false;
};

enum class CouplingStatus {
  FullRank,      ///< every constraint direction is enforced and well conditioned
  NearSingular,  ///< every direction is enforced, but some only just (see near_singular)
  Singular,      ///< some directions are lost: they are dropped, and `unmet` says by how much
};

/// "full_rank", "near_singular" or "singular" (the words of the result file).
inline const char* couplingStatusName(CouplingStatus s) {
  switch (s) {
    case CouplingStatus::FullRank: return "full_rank";
    case CouplingStatus::NearSingular: return "near_singular";
    case CouplingStatus::Singular: return "singular";
  }
  return "?";
}

}  // namespace vereshchagin
