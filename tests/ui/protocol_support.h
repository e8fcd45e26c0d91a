// Helpers of the protocol tests: a protocol of the default scenario's exercise (the paper
// sinusoid) and the spin box typing a therapist does (select the value, type, Enter).
#pragma once

#include <QAbstractSpinBox>
#include <QLineEdit>
#include <QTest>
#include <string>

#include "engine/run/simulator.h"
#include "ui_test_support.h"

namespace kjosim::ui::test {

/// The bundled exercise the protocol tests use: it starts and ends at rest, so the moves between
/// its sets need no more than the protocol's gentle move limits (the paper sinusoid starts at
/// 30.2 deg/s, above them).
inline QString protocolTestExercisePath() {
  return QString::fromStdString(profileDirs().bundled) + "/trajectories/seated-extension.json";
}

/// The default scenario with a protocol: blocks of the seated extension, each `sets` x `reps`
/// with `rest_s` between sets (the second block, if any, at 80 -> 120 % speed), the run fitted.
inline Scenario protocolScenario(int blocks, long long sets, long long reps, double rest_s) {
  Scenario sc = defaultScenario();
  Problems problems;
  const auto exercise = loadTrajectory(protocolTestExercisePath().toStdString(), problems);
  if (!exercise) throw std::runtime_error("seated-extension.json not found");
  sc.trajectory = *exercise;
  ProtocolSpec spec;
  spec.name = "Test session";
  for (int b = 0; b < blocks; ++b) {
    ProtocolBlock block;
    block.name = "Block " + std::to_string(b + 1);
    block.exercise = sc.trajectory;
    block.sets = sets;
    block.reps = reps;
    block.rest_s = rest_s;
    if (b == 1) {
      block.speed_first_percent = 80.0;
      block.speed_last_percent = 120.0;
    }
    spec.blocks.push_back(block);
  }
  sc.protocol = spec;
  fitRunToProtocol(sc);
  return sc;
}

/// Types `text` into a spin box as a user does: its text selected, the keys, then Enter.
inline void typeInto(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  QLineEdit* edit = box->findChild<QLineEdit*>();
  QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Return);
  QCoreApplication::processEvents();  // as between two actions of a user: the edit is recorded
}

/// A click, then the events it caused (the undo history records the change after them).
inline void click(QWidget* widget, QPoint at = {}) {
  QTest::mouseClick(widget, Qt::LeftButton, {}, at.isNull() ? widget->rect().center() : at);
  QCoreApplication::processEvents();
}

}  // namespace kjosim::ui::test
