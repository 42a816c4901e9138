#pragma once
// gtest assertions on a Status: EXPECT_TRUE(isOk(aba(...))) prints describe(status) when it fails;
// and the message of the ModelError a set-up call throws.

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "vereshchagin/algorithms/status.hpp"
#include "vereshchagin/model/model_error.hpp"

namespace vereshchagin::test {

inline ::testing::AssertionResult isOk(const Status& s) {
  if (s.ok()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << describe(s);
}

/// The status failed with this error (and, when given, this set/item and row).
inline ::testing::AssertionResult failedWith(const Status& s, InputError error, int item = -2, int row = -2) {
  if (s.error == error && (item == -2 || s.item == item) && (row == -2 || s.row == row))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got \"" << describe(s) << "\" (item " << s.item << ", row " << s.row
                                       << "), expected " << inputErrorName(error);
}

/// what() of the ModelError that f throws, or "" when it throws none.
inline std::string modelErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vereshchagin::test
