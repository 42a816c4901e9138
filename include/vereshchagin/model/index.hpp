#pragma once
// Typed indices: a model numbers three different things, and a call must not mix them.
//
//   LinkIndex   every link of the description (URDF links, tool and sensor frames), root first
//   JointIndex  every joint of the description, movable and fixed; joint j's child is a link
//   BodyIndex   the moving bodies the dynamics see: one per movable joint, in model order
//
// An index converts implicitly to int (so it indexes arrays and compares with counts), but is made
// from an int only explicitly, and never from an index of another kind:
//
//     const LinkIndex tool = model.linkIndex("tool0");
//     const BodyIndex body = model.bodyOfLink(tool);     // fine
//     model.linkName(body);                              // does not compile
//     model.linkName(3);                                 // does not compile: write LinkIndex(3)

#include <type_traits>

#include <Eigen/Core>

namespace vereshchagin {

template <typename Tag>
class Index {
 public:
  /// An invalid index (−1).
  constexpr Index() noexcept = default;
  constexpr explicit Index(int value) noexcept : value_(value) {}
  template <typename OtherTag, typename = std::enable_if_t<!std::is_same<Tag, OtherTag>::value>>
  Index(Index<OtherTag>) = delete;

  constexpr operator int() const noexcept { return value_; }
  constexpr int value() const noexcept { return value_; }
  constexpr bool isValid() const noexcept { return value_ >= 0; }

  constexpr Index& operator++() noexcept { ++value_; return *this; }
  constexpr Index operator++(int) noexcept { Index old = *this; ++value_; return old; }
  constexpr Index& operator--() noexcept { --value_; return *this; }
  constexpr Index operator--(int) noexcept { Index old = *this; --value_; return old; }

 private:
  int value_ = -1;
};

// Comparing indices of two different kinds is an error (without these, both would convert to int).
template <typename A, typename B, typename = std::enable_if_t<!std::is_same<A, B>::value>>
bool operator==(Index<A>, Index<B>) = delete;
template <typename A, typename B, typename = std::enable_if_t<!std::is_same<A, B>::value>>
bool operator!=(Index<A>, Index<B>) = delete;
template <typename A, typename B, typename = std::enable_if_t<!std::is_same<A, B>::value>>
bool operator<(Index<A>, Index<B>) = delete;

namespace index_tags {
struct Link {};
struct Joint {};
struct Body {};
}  // namespace index_tags

using LinkIndex = Index<index_tags::Link>;
using JointIndex = Index<index_tags::Joint>;
using BodyIndex = Index<index_tags::Body>;

/// The "body" of links rigidly attached to the fixed root: they move with nothing.
inline constexpr BodyIndex kRootBody{-1};

}  // namespace vereshchagin

// Eigen 3.4 reads m(i, j) with arguments that are neither integers nor enums as an indexed view
// (m(rows, cols) with index lists). Typed indices are single indices: say so, so that m(body, body)
// is an element. (Eigen 3.3 has no indexed views; the implicit conversion to int does it there.)
#if EIGEN_VERSION_AT_LEAST(3, 3, 90)
namespace Eigen::internal {
template <typename Tag>
struct is_valid_index_type<vereshchagin::Index<Tag>> {
  enum { value = true };
};
}  // namespace Eigen::internal
#endif
