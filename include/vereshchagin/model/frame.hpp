#pragma once
// The frames a caller can name for a spatial quantity attached to a link. Every API that takes or
// returns a spatial vector of a link takes one of these explicitly; none has a default.

namespace vereshchagin {

enum class Frame {
  /// Plücker coordinates of the root link: root axes, reference point at the root origin.
  Base,
  /// Plücker coordinates of the link's own frame: link axes, reference point at the link origin.
  Link,
  /// Root axes, reference point at the link origin (KDL's Vereshchagin `alfa`, Pinocchio's
  /// LOCAL_WORLD_ALIGNED).
  LinkBaseAligned,
};

inline const char* frameName(Frame f) {
  switch (f) {
    case Frame::Base: return "base";
    case Frame::Link: return "link";
    case Frame::LinkBaseAligned: return "base_aligned";
  }
  return "?";
}

/// Which acceleration of a link a quantity refers to.
enum class AccelerationKind {
  /// Featherstone's spatial acceleration: linear part = d/dt of the velocity of the body point that
  /// is at the frame's reference point (a fixed point in space for that instant).
  Spatial,
  /// The classical acceleration of the body point at the frame's reference point (spatial plus
  /// ω × v); the angular part is the same as Spatial.
  Classical,
};

}  // namespace vereshchagin
