#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/teleop/console_logic.h"

using rover_turn_assist::teleop::ConsoleLogic;
using rover_turn_assist::teleop::ConsoleState;
using rover_turn_assist::teleop::Outcome;
using rover_turn_assist::teleop::progressText;
using rover_turn_assist::teleop::remainingS;
using rover_turn_assist::teleop::sweepProgressText;

namespace
{
ConsoleLogic manual() { return ConsoleLogic(false, {"seven_atomic", "smooth"}); }
}  // namespace

TEST(ConsoleLogic, NothingToDoWithoutAPreview)
{
  ConsoleLogic logic = manual();
  EXPECT_FALSE(logic.requestExecute(0).accepted);
  EXPECT_FALSE(logic.requestCancel().accepted);
  EXPECT_FALSE(logic.requestReplan("smooth").accepted);
  EXPECT_EQ(logic.state(), ConsoleState::Idle);
}

TEST(ConsoleLogic, PreviewWaitsForConfirmation)
{
  ConsoleLogic logic = manual();
  EXPECT_FALSE(logic.onPreview(4));
  EXPECT_EQ(logic.state(), ConsoleState::Previewing);
  EXPECT_EQ(logic.previewId(), 4u);
  const auto decision = logic.requestExecute(4);
  EXPECT_TRUE(decision.accepted) << decision.message;
  EXPECT_EQ(logic.state(), ConsoleState::Executing);
  EXPECT_EQ(logic.executingId(), 4u);
  EXPECT_EQ(logic.previewId(), 0u);
}

TEST(ConsoleLogic, IdZeroConfirmsTheCurrentPreview)
{
  ConsoleLogic logic = manual();
  logic.onPreview(9);
  EXPECT_TRUE(logic.requestExecute(0).accepted);
  EXPECT_EQ(logic.executingId(), 9u);
}

TEST(ConsoleLogic, StaleConfirmationIsRefused)
{
  ConsoleLogic logic = manual();
  logic.onPreview(1);
  logic.onPreview(2);
  const auto decision = logic.requestExecute(1);
  EXPECT_FALSE(decision.accepted);
  EXPECT_NE(decision.message.find("current: 2"), std::string::npos) << decision.message;
  EXPECT_EQ(logic.state(), ConsoleState::Previewing);
}

TEST(ConsoleLogic, CancelDiscardsAPreview)
{
  ConsoleLogic logic = manual();
  logic.onPreview(3);
  EXPECT_TRUE(logic.requestCancel().accepted);
  EXPECT_EQ(logic.state(), ConsoleState::Idle);
  EXPECT_FALSE(logic.requestExecute(3).accepted);
}

TEST(ConsoleLogic, CancelWhileExecutingWaitsForTheOutcome)
{
  ConsoleLogic logic = manual();
  logic.onPreview(3);
  logic.requestExecute(3);
  EXPECT_TRUE(logic.requestCancel().accepted);
  EXPECT_TRUE(logic.cancelRequested());
  EXPECT_EQ(logic.state(), ConsoleState::Executing);
  logic.onExecutionDone(Outcome::Cancelled, "preempted");
  EXPECT_EQ(logic.state(), ConsoleState::Idle);
  EXPECT_EQ(logic.lastOutcome(), Outcome::Cancelled);
  EXPECT_FALSE(logic.cancelRequested());
}

TEST(ConsoleLogic, ReplanNeedsAKnownMethodAndNoRunningManeuver)
{
  ConsoleLogic logic = manual();
  logic.onPreview(5);
  EXPECT_TRUE(logic.requestReplan("smooth").accepted);
  EXPECT_FALSE(logic.requestReplan("teleport").accepted);
  logic.requestExecute(5);
  EXPECT_FALSE(logic.requestReplan("smooth").accepted);
}

TEST(ConsoleLogic, AutoExecuteStartsPreviewsWhenIdle)
{
  ConsoleLogic logic(true, {"seven_atomic"});
  EXPECT_TRUE(logic.onPreview(1));
  EXPECT_EQ(logic.state(), ConsoleState::Executing);
  EXPECT_EQ(logic.executingId(), 1u);
}

TEST(ConsoleLogic, PreviewDuringExecutionIsKeptButNotStarted)
{
  ConsoleLogic logic(true, {"seven_atomic"});
  logic.onPreview(1);
  EXPECT_FALSE(logic.onPreview(2));
  EXPECT_EQ(logic.state(), ConsoleState::Executing);
  EXPECT_FALSE(logic.requestExecute(2).accepted);
  logic.onExecutionDone(Outcome::Succeeded, "done");
  EXPECT_EQ(logic.state(), ConsoleState::Previewing);
  EXPECT_EQ(logic.previewId(), 2u);
  EXPECT_EQ(logic.lastOutcome(), Outcome::Succeeded);
}

TEST(ConsoleLogic, ProgressTextIsOneBasedAndClamped)
{
  EXPECT_EQ(progressText(2, 7, 0.424), "segment 3/7, 42 %");
  EXPECT_EQ(progressText(0, 1, 1.7), "segment 1/1, 100 %");
  EXPECT_EQ(progressText(2, 7, 0.5, 12.4), "segment 3/7, 50 %, 12 s left");
  EXPECT_EQ(progressText(2, 7, 0.5, -1.0), "segment 3/7, 50 %");
  EXPECT_DOUBLE_EQ(remainingS(0.25, 40.0), 30.0);
  EXPECT_DOUBLE_EQ(remainingS(1.5, 40.0), 0.0);
  EXPECT_DOUBLE_EQ(remainingS(std::nan(""), 40.0), 40.0);
  EXPECT_EQ(sweepProgressText(23, 51), "sweep 23/51, 45 %");
  EXPECT_EQ(sweepProgressText(205, 201), "sweep 205/201, 100 %");  // a slow servo: more scans than expected
  EXPECT_EQ(sweepProgressText(0, 0), "sweep 0/0, 0 %");
}

TEST(ConsoleLogic, ASweepThatEndedWithoutACloudIsToldApartFromProgressAndSuccess)
{
  using rover_turn_assist::teleop::isSweepFailure;
  using rover_turn_assist::teleop::sweepOutcomeText;
  EXPECT_EQ(sweepOutcomeText("ABORTED", "sweep failed (servo or laser)"),
            "sweep ABORTED: sweep failed (servo or laser)");
  EXPECT_EQ(sweepOutcomeText("SUCCEEDED", ""), "sweep SUCCEEDED");
  EXPECT_TRUE(isSweepFailure(sweepOutcomeText("ABORTED", "tilt set-point refused")));
  EXPECT_TRUE(isSweepFailure(sweepOutcomeText("PREEMPTED", "")));
  EXPECT_TRUE(isSweepFailure(sweepOutcomeText("REJECTED", "a sweep is already running")));
  EXPECT_TRUE(isSweepFailure("sweep request failed: the sweep action is not available"));
  EXPECT_FALSE(isSweepFailure(sweepOutcomeText("SUCCEEDED", "")));
  EXPECT_FALSE(isSweepFailure("sweep requested"));
  EXPECT_FALSE(isSweepFailure(sweepProgressText(23, 51)));
  EXPECT_FALSE(isSweepFailure("maneuver 3 ABORTED"));
}

TEST(ConsoleLogic, NewGoalWithdrawsThePreviewButNotTheRunningManeuver)
{
  ConsoleLogic logic = manual();
  logic.onPreview(3);
  EXPECT_EQ(logic.withdrawPreview(), 3u);
  EXPECT_EQ(logic.state(), ConsoleState::Idle);
  EXPECT_FALSE(logic.requestExecute(3).accepted);
  EXPECT_EQ(logic.withdrawPreview(), 0u);

  logic.onPreview(4);
  ASSERT_TRUE(logic.requestExecute(4).accepted);
  logic.onPreview(5);                      // kept for after the execution...
  EXPECT_EQ(logic.withdrawPreview(), 5u);  // ...until a newer goal makes it stale
  EXPECT_EQ(logic.state(), ConsoleState::Executing);
  EXPECT_EQ(logic.executingId(), 4u);
  logic.onExecutionDone(Outcome::Succeeded, "done");
  EXPECT_EQ(logic.state(), ConsoleState::Idle);
}

TEST(ConsoleLogic, RepeatedPreviewIsNotExecutedTwice)
{
  ConsoleLogic logic(true, {"seven_atomic"});
  EXPECT_TRUE(logic.onPreview(6));
  EXPECT_FALSE(logic.onPreview(6));
  logic.onExecutionDone(Outcome::Succeeded, "done");
  EXPECT_EQ(logic.state(), ConsoleState::Idle);
  EXPECT_EQ(logic.previewId(), 0u);
}
