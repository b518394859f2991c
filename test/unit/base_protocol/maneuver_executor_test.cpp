// ManeuverExecutor on scripted telemetry (no C167, no ROS): acceptance, the segment window and
// speeds, progress, success, the faults that fail a run, cancel, and segment ids across runs.
#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/base_protocol/maneuver_executor.h"
#include "segment_specs.h"

using namespace rover_turn_assist::base_protocol;
using test::arc;
using test::straight;

namespace
{
constexpr double WHEELBASE_M = 0.4;

ExecutorConfig config()
{
  ExecutorConfig c;
  c.limits.wheelbase_m = WHEELBASE_M;
  c.limits.max_steering_rad = 0.45;
  c.maneuver_speed_mps = 0.3;
  c.max_reverse_speed_mps = 0.2;
  return c;
}

const LinkCondition LINK_UP{false, true, 0};

Telemetry telemetry(std::uint16_t active_id, double active_progress_m, std::uint16_t last_completed_id, bool moving,
                    std::uint16_t faults = 0)
{
  Telemetry t;
  t.active_segment_id = active_id;
  t.active_progress_m = active_progress_m;
  t.last_completed_segment_id = last_completed_id;
  t.status = moving ? status::MOVING : 0;
  t.faults = faults;
  return t;
}

/// Send everything the window allows, as the bridge does; @return the ids sent.
std::vector<std::uint16_t> sendAll(ManeuverExecutor& e, std::size_t queue_capacity)
{
  std::vector<std::uint16_t> ids;
  for (auto next = e.nextSegments(queue_capacity); !next.empty(); next = e.nextSegments(queue_capacity))
  {
    ids.push_back(next.front().segment_id);
    e.segmentSent(std::nullopt);
  }
  return ids;
}
}  // namespace

TEST(ManeuverExecutor, RefusesBadGoalsAndBadLinkConditions)
{
  ManeuverExecutor e(config());
  const std::vector<ManeuverSegmentSpec> good{straight(0.5)};
  const std::string bad = e.start({arc(0.6, 0.3)}, LINK_UP, {});
  EXPECT_EQ(bad.rfind("maneuver rejected: maneuver segment 0", 0), 0u) << bad;
  EXPECT_NE(e.start(good, {true, true, 0}, {}).find("emergency stop"), std::string::npos);
  EXPECT_NE(e.start(good, {false, false, 0}, {}).find("link is down"), std::string::npos);
  EXPECT_NE(e.start(good, {false, true, fault::COLLISION}, {}).find("COLLISION"), std::string::npos);
  EXPECT_NE(e.start(good, {false, true, fault::WATCHDOG}, {}).find("WATCHDOG"), std::string::npos);
  EXPECT_FALSE(e.active());
  // A low battery or a dropped queue of an earlier maneuver does not block a new one.
  EXPECT_EQ(e.start(good, {false, true, fault::LOW_BATTERY | fault::SEGMENT_ABORTED}, {}), "");
  EXPECT_TRUE(e.active());
  EXPECT_NE(e.start(good, LINK_UP, {}).find("another maneuver"), std::string::npos);
}

TEST(ManeuverExecutor, StreamsAWindowOfSegmentsAtTheirSpeeds)
{
  ManeuverExecutor e(config());
  ASSERT_EQ(e.start({straight(0.2), arc(0.3, 0.1, -1), straight(0.0001), straight(0.3), arc(-0.2, 0.2)}, LINK_UP, {}),
            "");
  EXPECT_EQ(e.segmentCount(), 4u);  // the 0.1 mm segment is below the wire resolution
  EXPECT_NEAR(e.totalLength(), 0.8, 1e-12);
  // Queue capacity 1: the active segment plus one queued.
  const std::vector<Segment> first = e.nextSegments(1);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].segment_id, 1);
  EXPECT_DOUBLE_EQ(first[0].distance_m, 0.2);
  EXPECT_DOUBLE_EQ(first[0].speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(first[1].distance_m, -0.1);
  EXPECT_DOUBLE_EQ(first[1].steering_rad, 0.3);
  EXPECT_DOUBLE_EQ(first[1].speed_mps, 0.2);  // reverse: at most max_reverse_speed_mps
  EXPECT_EQ(sendAll(e, 1), (std::vector<std::uint16_t>{1, 2}));
  EXPECT_EQ(e.sentCount(), 2u);
  // The first one completed: one more fits.
  e.onTelemetry(telemetry(2, 0.05, 1, true));
  EXPECT_EQ(sendAll(e, 1), (std::vector<std::uint16_t>{3}));
  e.onTelemetry(telemetry(3, 0.1, 2, true));
  EXPECT_EQ(sendAll(e, 1), (std::vector<std::uint16_t>{4}));
  EXPECT_TRUE(e.nextSegments(1).empty());  // all sent
  EXPECT_FALSE(e.takeAbort());
}

TEST(ManeuverExecutor, ProgressFeedbackAndSuccessOnceTheRoverStands)
{
  ManeuverExecutor e(config());
  const PlanarPose start{1.0, 2.0, M_PI / 2};
  ASSERT_EQ(e.start({straight(0.4), straight(0.6)}, LINK_UP, start), "");
  sendAll(e, 4);
  e.onTelemetry(telemetry(1, 0.1, 0, true));
  // Odometry 0.1 m along the start heading, 2 cm to its left: the planned pose at 0.1 m.
  ManeuverFeedback f = e.feedback({1.0 - 0.02, 2.1, M_PI / 2});
  EXPECT_EQ(f.segment_index, 0u);
  EXPECT_NEAR(f.progress, 0.1, 1e-12);
  EXPECT_NEAR(f.position_error_m, 0.02, 1e-9);
  EXPECT_NEAR(f.heading_error_rad, 0.0, 1e-12);
  EXPECT_FALSE(e.outcome(start, true));
  // A progress beyond the segment's length counts as its length.
  e.onTelemetry(telemetry(2, 0.7, 1, true));
  f = e.feedback(start);
  EXPECT_EQ(f.segment_index, 1u);
  EXPECT_NEAR(f.progress, 1.0, 1e-12);
  // Both completed but still rolling: not yet done.
  e.onTelemetry(telemetry(0, 0.0, 2, true));
  EXPECT_FALSE(e.outcome(start, true));
  e.onTelemetry(telemetry(0, 0.0, 2, false));
  const auto o = e.outcome({1.0, 3.0, M_PI / 2 + 0.01}, true);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->kind, ManeuverOutcome::Kind::SUCCEEDED);
  EXPECT_EQ(o->message, "maneuver completed");
  EXPECT_NEAR(o->final_position_error_m, 0.0, 1e-9);
  EXPECT_NEAR(o->final_heading_error_rad, 0.01, 1e-12);
  EXPECT_FALSE(e.active());
  EXPECT_FALSE(e.outcome(start, true));
}

TEST(ManeuverExecutor, CollisionNackAndDroppedQueueFailTheRunAndAskForAnAbort)
{
  {
    ManeuverExecutor e(config());
    ASSERT_EQ(e.start({straight(0.5)}, LINK_UP, {}), "");
    sendAll(e, 4);
    e.onTelemetry(telemetry(1, 0.1, 0, true, fault::COLLISION));
    EXPECT_TRUE(e.takeAbort());
    EXPECT_FALSE(e.takeAbort());  // once
    const auto o = e.outcome({}, true);
    ASSERT_TRUE(o);
    EXPECT_EQ(o->kind, ManeuverOutcome::Kind::FAILED);
    EXPECT_EQ(o->message, "the C167 reports a collision");
  }
  {
    ManeuverExecutor e(config());
    ASSERT_EQ(e.start({straight(0.5), straight(0.5)}, LINK_UP, {}), "");
    e.segmentSent(std::nullopt);
    e.segmentSent(static_cast<std::uint8_t>(NackReason::BAD_LENGTH));
    EXPECT_TRUE(e.nextSegments(4).empty());
    // Segment 0 is queued on the C167: the run ends only after its ABORT was taken.
    EXPECT_FALSE(e.outcome({}, true));
    EXPECT_TRUE(e.takeAbort());
    const auto o = e.outcome({}, true);
    ASSERT_TRUE(o);
    EXPECT_EQ(o->kind, ManeuverOutcome::Kind::FAILED);
    EXPECT_EQ(o->message,
              "the C167 refused segment 1: " + nackReasonName(static_cast<std::uint8_t>(NackReason::BAD_LENGTH)));
  }
  {
    ManeuverExecutor e(config());
    ASSERT_EQ(e.start({straight(0.5)}, LINK_UP, {}), "");
    sendAll(e, 4);
    // Latched from an earlier maneuver, before ours ran: ignored.
    e.onTelemetry(telemetry(0, 0.0, 0, false, fault::SEGMENT_ABORTED));
    EXPECT_FALSE(e.outcome({}, true));
    e.onTelemetry(telemetry(1, 0.1, 0, true));
    e.onTelemetry(telemetry(0, 0.0, 0, false, fault::SEGMENT_ABORTED));
    EXPECT_TRUE(e.takeAbort());
    const auto o = e.outcome({}, true);
    ASSERT_TRUE(o);
    EXPECT_EQ(o->message, "the C167 dropped the segment queue");
  }
}

TEST(ManeuverExecutor, CancelAbortsAndEndsOnceTheRoverStands)
{
  ManeuverExecutor e(config());
  ASSERT_EQ(e.start({straight(1.0), straight(1.0)}, LINK_UP, {}), "");
  e.nextSegments(4);
  e.segmentSent(std::nullopt);
  e.onTelemetry(telemetry(1, 0.2, 0, true));
  e.cancel();
  EXPECT_TRUE(e.nextSegments(4).empty());  // nothing more is queued
  // Standing before the ABORT went out does not count.
  e.onTelemetry(telemetry(1, 0.2, 0, false));
  EXPECT_FALSE(e.outcome({}, true));
  EXPECT_TRUE(e.takeAbort());
  e.onTelemetry(telemetry(1, 0.25, 0, true));
  EXPECT_FALSE(e.outcome({}, true));
  e.onTelemetry(telemetry(0, 0.0, 0, false));
  const auto o = e.outcome({}, true);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->kind, ManeuverOutcome::Kind::CANCELED);
  EXPECT_EQ(o->message, "canceled");
}

TEST(ManeuverExecutor, CanceledRunEndsWhenTheLinkIsDownAndFailuresKeepTheCancel)
{
  ManeuverExecutor e(config());
  ASSERT_EQ(e.start({straight(1.0)}, LINK_UP, {}), "");
  e.cancel();
  EXPECT_FALSE(e.outcome({}, true));
  auto o = e.outcome({}, false);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->kind, ManeuverOutcome::Kind::CANCELED);

  ASSERT_EQ(e.start({straight(1.0)}, LINK_UP, {}), "");
  e.cancel();
  e.fail("C167 link lost: unplugged");
  o = e.outcome({}, true);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->kind, ManeuverOutcome::Kind::CANCELED);
  EXPECT_EQ(o->message, "C167 link lost: unplugged");

  // cancel() and fail() do nothing without a run, and a finished run keeps its result.
  e.cancel();
  e.fail("emergency stop");
  EXPECT_FALSE(e.active());
  ASSERT_EQ(e.start({straight(0.1)}, LINK_UP, {}), "");
  EXPECT_EQ(sendAll(e, 4), (std::vector<std::uint16_t>{3}));
  e.onTelemetry(telemetry(0, 0.0, 3, false));
  e.fail("too late");
  o = e.outcome({}, true);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->kind, ManeuverOutcome::Kind::SUCCEEDED);
}

TEST(ManeuverExecutor, SegmentIdsAreConsecutiveAndRestartBeforeTheyWrap)
{
  ManeuverExecutor e(config());
  std::vector<ManeuverSegmentSpec> many(1000, straight(0.01));
  std::uint16_t expected_first = 1;
  for (int run = 0; run < 70; ++run)
  {
    ASSERT_EQ(e.start(many, LINK_UP, {}), "");
    const std::vector<Segment> next = e.nextSegments(2000);
    ASSERT_EQ(next.size(), 1000u);
    if (expected_first + 1000u > 65535u)
      expected_first = 1;
    EXPECT_EQ(next.front().segment_id, expected_first) << "run " << run;
    for (std::size_t i = 0; i < next.size(); ++i)
      ASSERT_EQ(next[i].segment_id, expected_first + i);
    expected_first = static_cast<std::uint16_t>(expected_first + 1000);
    e.fail("next");
    ASSERT_TRUE(e.outcome({}, true));
  }
}

TEST(ManeuverExecutor, AFailedRunWithQueuedSegmentsEndsOnlyAfterItsAbortOrWithTheLinkDown)
{
  ManeuverExecutor e(config());
  ASSERT_EQ(e.start({straight(1.0), straight(1.0)}, LINK_UP, {}), "");
  sendAll(e, 4);
  e.fail("emergency stop");
  // Collected before the I/O thread sent ABORT, the C167 would drive the queue to its watchdog.
  EXPECT_FALSE(e.outcome({}, true));
  EXPECT_TRUE(e.active());
  EXPECT_TRUE(e.takeAbort());
  auto o = e.outcome({}, true);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->kind, ManeuverOutcome::Kind::FAILED);
  EXPECT_EQ(o->message, "emergency stop");

  // With the link down no ABORT can go out: the C167's watchdog stops the rover.
  ASSERT_EQ(e.start({straight(1.0)}, LINK_UP, {}), "");
  sendAll(e, 4);
  e.fail("C167 link lost: unplugged");
  o = e.outcome({}, false);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->kind, ManeuverOutcome::Kind::FAILED);
}
