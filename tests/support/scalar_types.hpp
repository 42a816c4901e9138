#pragma once
// The floating-point types a typed test suite runs over, with readable test names:
//
//   template <typename Scalar> class MyTest : public ::testing::Test {};
//   TYPED_TEST_SUITE(MyTest, vereshchagin::test::FloatingScalars, vereshchagin::test::ScalarName);
//
// gives MyTest/double.Case and MyTest/float.Case.

#include <string>
#include <type_traits>

#include <gtest/gtest.h>

namespace vereshchagin::test {

using FloatingScalars = ::testing::Types<double, float>;

struct ScalarName {
  template <typename T>
  static std::string GetName(int index) {
    if (std::is_same<T, double>::value) return "double";
    if (std::is_same<T, float>::value) return "float";
    if (std::is_same<T, long double>::value) return "long_double";
    return "type" + std::to_string(index);
  }
};

}  // namespace vereshchagin::test
