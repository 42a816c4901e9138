#pragma once
// The reference frames a caller can name for a spatial quantity of a link (Pinocchio calls the same
// idea ReferenceFrame: WORLD, LOCAL, LOCAL_WORLD_ALIGNED). Every API that takes or returns a spatial
// vector of a link takes one of these explicitly; none has a default. The names are the task file's.

namespace vereshchagin {

enum class ReferenceFrame {
  /// "base": Plücker coordinates of the root link: root axes, reference point at the root origin.
  Base,
  /// "link": Plücker coordinates of the link's own frame: link axes, reference point at the link origin.
  Link,
  /// "base_aligned": root axes, reference point at the link origin (KDL's Vereshchagin `alfa`,
  /// Pinocchio's LOCAL_WORLD_ALIGNED).
  BaseAligned,
};

/// "base", "link" or "base_aligned".
inline const char* referenceFrameName(ReferenceFrame f) {
  switch (f) {
    case ReferenceFrame::Base: return "base";
    case ReferenceFrame::Link: return "link";
    case ReferenceFrame::BaseAligned: return "base_aligned";
  }
  return "?";
}

/// Which acceleration of a link a quantity refers to.
enum class AccelerationKind {
  /// "spatial": Featherstone's spatial acceleration: linear part = d/dt of the velocity of the body
  /// point that is at the frame's reference point (a fixed point in space for that instant).
  Spatial,
  /// "classical": the classical acceleration of the body point at the frame's reference point
  /// (spatial plus ω × v); the angular part is the same as Spatial.
  Classical,
};

/// False for a value cast from an integer that names none of the frames (the algorithms refuse it).
constexpr bool isKnownFrame(ReferenceFrame f) {
  return f == ReferenceFrame::Base || f == ReferenceFrame::Link || f == ReferenceFrame::BaseAligned;
}
constexpr bool isKnownKind(AccelerationKind k) { return k == AccelerationKind::Spatial || k == AccelerationKind::Classical; }

/// "spatial" or "classical".
inline const char* accelerationKindName(AccelerationKind k) {
  return k == AccelerationKind::Classical ? "classical" : "spatial";
}

}  // namespace vereshchagin
