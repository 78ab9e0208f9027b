// The command sequencer against the listing's move-joint / run-joint loops:
// order entry in 0.015 rev pieces with the remainder last, the completion
// test, the next move starting at the completing tick, time-outs.
#include <gtest/gtest.h>

#include "common/units.h"
#include "models/joint_actuator/joint_command_sequencer.h"

namespace aquasim::joint_actuator {
namespace {

constexpr double kPeriod = 0.001;

TEST(JointCommandSequencer, EntersAMoveInPiecesWithTheRemainderLast) {
  for (const double sign : {1.0, -1.0}) {
    MoveListCommand command;
    command.moves_rev = {sign * 0.25};
    JointCommandSequencer sequencer(command, kPeriod);
    PulseCounter counter;
    std::vector<sim::Event> events;
    const ShaftState far_away{sign * -10.0, 0.0, 0.0};  // never completes
    // 0.25 rev = 16 pieces of 0.015 rev, then the 0.01 rev remainder.
    for (int k = 0; k < 16; ++k) {
      sequencer.Tick(k * kPeriod, far_away, counter, events);
      ASSERT_NEAR(units::RadToRev(counter.Ordered()), sign * 0.015 * (k + 1), 1e-12);
    }
    sequencer.Tick(16 * kPeriod, far_away, counter, events);
    EXPECT_NEAR(units::RadToRev(counter.Ordered()), sign * 0.25, 1e-12);
    sequencer.Tick(17 * kPeriod, far_away, counter, events);
    EXPECT_NEAR(units::RadToRev(counter.Ordered()), sign * 0.25, 1e-12);
    EXPECT_TRUE(events.empty());
  }
}

TEST(JointCommandSequencer, CompletionStartsTheNextMoveAtTheSameTick) {
  MoveListCommand command;
  command.moves_rev = {0.015, 0.5};
  JointCommandSequencer sequencer(command, kPeriod);
  PulseCounter counter;
  std::vector<sim::Event> events;
  // Tick 0 enters the whole first move (one piece, remainder 0).
  sequencer.Tick(0.0, ShaftState{0.0, 0.0, 0.0}, counter, events);
  const double first = units::RevToRad(0.015);
  EXPECT_NEAR(counter.Ordered(), first, 1e-12);
  // The shaft arrives within 0.05 rad but the motor is too fast: not complete.
  sequencer.Tick(kPeriod, ShaftState{first - 0.04, 0.0, 11.0}, counter, events);
  EXPECT_TRUE(events.empty());
  // Slow enough: complete, and the second move's first piece goes in now.
  const sim::TickReport report =
      sequencer.Tick(2 * kPeriod, ShaftState{first - 0.04, 0.0, 9.0}, counter, events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, sim::EventKind::kMoveComplete);
  EXPECT_EQ(events[0].move, 0);
  EXPECT_EQ(events[0].FileIndex(), 0);
  EXPECT_DOUBLE_EQ(events[0].value, 2 * kPeriod);
  EXPECT_FALSE(report.complete);
  EXPECT_NEAR(counter.Ordered(), first + units::RevToRad(0.015), 1e-12);
}

TEST(JointCommandSequencer, RepeatMoveRepeatsAndCompletes) {
  RepeatMoveCommand command;
  command.move_rev = -0.015;
  command.repeat = 3;
  JointCommandSequencer sequencer(command, kPeriod);
  PulseCounter counter;
  std::vector<sim::Event> events;
  // A shaft that follows the orders exactly completes each move one tick later.
  sim::TickReport report;
  for (int k = 0; k < 10 && !report.complete; ++k) {
    report = sequencer.Tick(k * kPeriod, ShaftState{counter.Ordered(), 0.0, 0.0}, counter, events);
  }
  EXPECT_TRUE(report.complete);
  EXPECT_NEAR(units::RadToRev(counter.Ordered()), -0.045, 1e-12);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events.back().kind, sim::EventKind::kCommandComplete);
}

TEST(JointCommandSequencer, MoveTimeOutFails) {
  MoveListCommand command;
  command.moves_rev = {1.0};
  command.settings.move_timeout = 0.5;
  JointCommandSequencer sequencer(command, kPeriod);
  PulseCounter counter;
  std::vector<sim::Event> events;
  sim::TickReport report;
  int k = 0;
  for (; k < 2000 && !report.failure; ++k) {
    report = sequencer.Tick(k * kPeriod, ShaftState{0.0, 0.0, 0.0}, counter, events);
  }
  ASSERT_TRUE(report.failure.has_value());
  EXPECT_EQ(k - 1, 501);  // first tick with t − start > 0.5 s
  EXPECT_NE(report.failure->find("move 1 of 1 (+1 rev)"), std::string::npos) << *report.failure;
}

TEST(JointCommandSequencer, SpeedCommandEntersSpeedTimesPeriod) {
  SpeedCommand command{6.0, 0.1, 60.0};
  JointCommandSequencer sequencer(command, kPeriod);
  PulseCounter counter;
  std::vector<sim::Event> events;
  const double order = units::RpmToRadPerSec(6.0);
  sequencer.Tick(0.0, ShaftState{0.0, 0.0, 0.0}, counter, events);
  EXPECT_NEAR(counter.Ordered(), order * kPeriod, 1e-15);
  const sim::TickReport report =
      sequencer.Tick(kPeriod, ShaftState{0.0, order - 0.05, 0.0}, counter, events);
  EXPECT_TRUE(report.complete);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, sim::EventKind::kSpeedReached);
}

}  // namespace
}  // namespace aquasim::joint_actuator
