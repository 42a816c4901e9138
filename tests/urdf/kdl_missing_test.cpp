// Compiled instead of kdl_crosscheck_test.cpp when orocos_kdl or kdl_parser is not installed, so that
// the missing cross-check shows up as a skipped test rather than silently disappearing.

#include <gtest/gtest.h>

TEST(urdf_kdl_crosscheck, SkippedBecauseKdlIsMissing) {
  GTEST_SKIP() << "KDL not installed: " << VERESHCHAGIN_KDL_MISSING
               << " (install liborocos-kdl-dev and libkdl-parser-dev to cross-check FK, RNEA and ABA)";
}
