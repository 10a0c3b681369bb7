#pragma once
// The main() of a tier-3 (label "gl") suite: exits with 77, which ctest reports as skipped,
// when there is no X display; otherwise sets the surface format the VTK bridge needs (a 3.2
// core context, before QApplication, as adarpg-console does) and runs the suite.
#include "widgets/views/VtkView.h"

#include <QApplication>
#include <QTest>

#include <cstdio>

namespace adarpg::test {

constexpr int kGlSkipped = 77; // ctest's SKIP_RETURN_CODE for the gl suites

template <class Suite>
int glTestMain(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY")) {
    std::printf("SKIP: no X display (run under xvfb-run, as scripts/test.sh does)\n");
    return kGlSkipped;
  }
  widgets::VtkView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  Suite suite;
  return QTest::qExec(&suite, argc, argv);
}

} // namespace adarpg::test
