// Compiled instead of kdl_crosscheck_test.cpp when orocos_kdl or kdl_parser is not installed (or in the
// sanitizer build), so that the missing cross-check shows up as a skipped test rather than silently
// disappearing.

#include <gtest/gtest.h>

TEST(urdf_kdl_crosscheck, SkippedBecauseKdlIsMissing) {
  GTEST_SKIP() << "KDL cross-check: " << VERESHCHAGIN_KDL_MISSING
               << " (with liborocos-kdl-dev and libkdl-parser-dev installed, FK, RNEA and ABA are cross-checked)";
}
