#pragma once
// Wrenches the environment applies on links, each in a frame the caller names.

#include <vector>

#include "vereshchagin/algorithms/kinematics.hpp"

namespace vereshchagin {

/// A wrench [f; n] applied BY the environment ON `link`, written in `frame` (see Frame).
template <typename Scalar>
struct LinkWrench {
  int link;
  Frame frame;
  Force<Scalar> wrench;
};

template <typename Scalar>
using LinkWrenches = std::vector<LinkWrench<Scalar>>;

/// Fills ws.f_ext with every wrench in body coordinates (needs ws.x_base). Wrenches on links fixed
/// to the root do nothing on a fixed base and are dropped.
template <typename Scalar>
void gatherExternalWrenches(const Model<Scalar>& model, Workspace<Scalar>& ws, const LinkWrenches<Scalar>& wrenches) {
  for (auto& f : ws.f_ext) f = Force<Scalar>::Zero();
  for (const auto& w : wrenches) {
    const int b = model.linkBody(w.link);
    if (b == kRootBody) continue;
    ws.f_ext[b] += frameInBody(model, ws, w.link, w.frame) * w.wrench;
  }
}

}  // namespace vereshchagin
