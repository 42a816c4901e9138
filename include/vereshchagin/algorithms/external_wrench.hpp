#pragma once
// Wrenches the environment applies on links, each in a frame the caller names.

#include <vector>

#include "vereshchagin/algorithms/kinematics.hpp"

namespace vereshchagin {

/// A wrench [f; n] applied BY the environment ON `link`, written in `frame` (see ReferenceFrame).
template <typename Scalar>
struct LinkWrench {
  LinkIndex link;
  ReferenceFrame frame = ReferenceFrame::Link;
  Force<Scalar> wrench;
};

template <typename Scalar>
using LinkWrenches = std::vector<LinkWrench<Scalar>>;

namespace detail {

/// Every wrench on a link of the model, in a known frame, and finite.
template <typename Scalar>
Status checkWrenches(const Model<Scalar>& model, const LinkWrenches<Scalar>& wrenches) {
  for (std::size_t k = 0; k < wrenches.size(); ++k) {
    const Status s = checkLink(model, wrenches[k].link, static_cast<int>(k));
    if (!s.ok()) return s;
    if (!isKnownFrame(wrenches[k].frame)) return Status::failure(InputError::UnknownFrame, static_cast<int>(k));
    if (!wrenches[k].wrench.toVector().allFinite()) return Status::failure(InputError::NonFiniteWrench, static_cast<int>(k));
  }
  return Status::success();
}

/// Fills ws.f_ext with every wrench in body coordinates (needs ws.x_base; the wrenches are checked).
/// Wrenches on links fixed to the root do nothing on a fixed base and are dropped.
template <typename Scalar>
void gatherExternalWrenches(const Model<Scalar>& model, Workspace<Scalar>& ws, const LinkWrenches<Scalar>& wrenches) {
  for (auto& f : ws.f_ext) f = Force<Scalar>::Zero();
  for (const auto& w : wrenches) {
    const BodyIndex b = model.bodyOfLink(w.link);
    if (b == kRootBody) continue;
    ws.f_ext[b] += frameInBody(model, ws, w.link, w.frame) * w.wrench;
  }
}

}  // namespace detail

}  // namespace vereshchagin
