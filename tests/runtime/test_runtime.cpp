// Runtime: histograms, the triple buffer, the bounded queue, the fixed-rate loop's bookkeeping, and
// the motion node's watchdog and sequence checks.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "../support/alloc_counter.hpp"
#include "quadfuzz/runtime/actuation_delay.hpp"
#include "quadfuzz/runtime/fixed_rate_loop.hpp"
#include "quadfuzz/runtime/motion_node.hpp"
#include "quadfuzz/runtime/spsc_queue.hpp"
#include "quadfuzz/runtime/triple_buffer.hpp"

namespace quadfuzz::runtime {
namespace {

TEST(Histogram, PercentilesAndOverflow) {
  Histogram h(10);  // 10 ns bins
  for (int v = 0; v < 100; ++v)
    h.record(v * 10 + 5);  // one value per bin 0..99
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.percentile(0.5), 500);
  EXPECT_EQ(h.percentile(0.99), 990);
  EXPECT_EQ(h.percentile(1.0), 995);  // capped at the maximum seen
  EXPECT_EQ(h.max_ns(), 995);
  h.record(10 * Histogram::kBins + 7);
  EXPECT_EQ(h.overflow(), 1u);
  EXPECT_EQ(h.percentile(1.0), 10 * Histogram::kBins + 7);
  h.record(-5);  // a negative time counts as 0
  EXPECT_EQ(h.count(), 102u);
}

struct Pair {
  uint64_t a = 0, b = 0;  // always written equal: a torn read would differ
};

TEST(TripleBuffer, ReaderSeesWholeNewestValuesInOrder) {
  TripleBuffer<Pair> tb;
  Pair p;
  EXPECT_FALSE(tb.read(p));
  EXPECT_TRUE(tb.write({1, 1}));
  EXPECT_FALSE(tb.write({2, 2}));  // replaced the unread {1, 1}
  ASSERT_TRUE(tb.read(p));
  EXPECT_EQ(p.a, 2u);  // the newest; the older one was overwritten
  EXPECT_FALSE(tb.read(p));

  constexpr uint64_t kN = 200000;
  std::thread writer([&] {
    for (uint64_t i = 1; i <= kN; ++i)
      tb.write({i, i});
  });
  uint64_t last = 0, reads = 0;  // each read is newer than the one before it
  while (last < kN) {
    if (tb.read(p)) {
      ASSERT_EQ(p.a, p.b) << "torn value";
      ASSERT_GT(p.a, last) << "went back in time";
      last = p.a;
      ++reads;
    }
  }
  writer.join();
  EXPECT_GT(reads, 0u);
}

TEST(SpscQueue, KeepsEveryValueInOrderAndRefusesWhenFull) {
  SpscQueue<Pair, 3> q;
  Pair p;
  EXPECT_FALSE(q.pop(p));
  EXPECT_TRUE(q.push({1, 1}));
  EXPECT_TRUE(q.push({2, 2}));
  EXPECT_TRUE(q.push({3, 3}));
  EXPECT_FALSE(q.push({4, 4}));  // full: refused, the three kept
  for (uint64_t want : {1u, 2u, 3u}) {
    ASSERT_TRUE(q.pop(p));
    EXPECT_EQ(p.a, want);
  }
  EXPECT_FALSE(q.pop(p));
  EXPECT_TRUE(q.push({5, 5}));  // round the ring
  ASSERT_TRUE(q.pop(p));
  EXPECT_EQ(p.a, 5u);

  // Across threads: every value pushed is popped once, whole and in order.
  SpscQueue<Pair, 8> ring;
  constexpr uint64_t kN = 100000;
  std::thread writer([&] {
    for (uint64_t i = 1; i <= kN; ++i)
      while (!ring.push({i, i})) {
      }
  });
  uint64_t next = 1;
  while (next <= kN) {
    if (ring.pop(p)) {
      ASSERT_EQ(p.a, p.b) << "torn value";
      ASSERT_EQ(p.a, next) << "lost or reordered";
      ++next;
    }
  }
  writer.join();
  EXPECT_FALSE(ring.pop(p));
}

TEST(FixedRateLoop, RunsTheTicksAndCountsOverruns) {
  FixedRateLoop loop(2'000'000);  // 2 ms
  std::atomic<bool> stop{false};
  int calls = 0;
  loop.run(
      [&](uint64_t i) {
        ++calls;
        if (i == 5) std::this_thread::sleep_for(std::chrono::milliseconds(7));  // > 3 periods
      },
      stop, 20);
  EXPECT_EQ(calls, 20);
  EXPECT_EQ(loop.stats().ticks, 20u);
  EXPECT_EQ(loop.stats().period.count(), 19u);
  EXPECT_GE(loop.stats().overruns, 1u);
  EXPECT_GE(loop.stats().missed_periods, 3u);
  EXPECT_GE(loop.stats().runtime.max_ns(), 7'000'000);
  EXPECT_GE(loop.stats().period.max_ns(), 7'000'000);
}

TEST(FixedRateLoop, StopsWhenAsked) {
  FixedRateLoop loop(1'000'000);
  std::atomic<bool> stop{false};
  int calls = 0;
  loop.run(
      [&](uint64_t i) {
        ++calls;
        if (i == 3) stop = true;
      },
      stop);
  EXPECT_EQ(calls, 4);
}

MotionInput at(int64_t utime_us) {
  MotionInput in;
  in.utime = utime_us;
  return in;
}

MotionInput with_command(int64_t utime_us, int32_t seq, int8_t code) {
  MotionInput in = at(utime_us);
  in.command = StepCommandIn{utime_us, seq, static_cast<gait::StepCommand>(code)};
  return in;
}

TEST(MotionNode, StandsUntilTheFirstCommand) {
  MotionNode node(MotionConfig{});
  const MotionOutput o = node.step(at(0));
  EXPECT_TRUE(o.watchdog_stopped);
  EXPECT_EQ(o.executing, gait::StepCommand::kStop);
  EXPECT_EQ(node.counters().watchdog_trips, 0u);  // never had a command: not a trip
}

TEST(MotionNode, WatchdogStopsTheRobotAfterTheTimeout) {
  MotionConfig cfg;
  MotionNode node(cfg);
  const int64_t tick = 8000;  // us
  int64_t t = 0;
  node.step(with_command(t, 1, 0));  // MF
  for (int k = 0; k < 100; ++k) {
    t += tick;
    const MotionOutput o = node.step(at(t));
    ASSERT_EQ(o.watchdog_stopped, t > cfg.command_timeout_us) << t;
    ASSERT_EQ(o.executing,
              o.watchdog_stopped ? gait::StepCommand::kStop : gait::StepCommand::kMoveForward);
  }
  EXPECT_EQ(node.counters().watchdog_trips, 1u);
  // Walking decelerates to a stand: the executed velocity reaches zero.
  gait::BodyVelocity v{1, 1, 1};
  for (int k = 0; k < 2000; ++k)
    v = node.step(at(t += tick)).walk.velocity;
  EXPECT_EQ(v, gait::BodyVelocity{});
  // A fresh command resumes walking.
  EXPECT_EQ(node.step(with_command(t += tick, 2, 3)).executing, gait::StepCommand::kTurnLeft);
}

TEST(MotionNode, SequenceGapsReorderingAndBadCodesAreCounted) {
  MotionNode node(MotionConfig{});
  node.step(with_command(0, 10, 0));
  node.step(with_command(8000, 13, 0));  // 11, 12 lost
  EXPECT_EQ(node.counters().lost, 2u);
  const MotionOutput o = node.step(with_command(16000, 12, 4));  // older: ignored
  EXPECT_EQ(node.counters().reordered, 1u);
  EXPECT_EQ(o.executing, gait::StepCommand::kMoveForward);
  const MotionOutput bad = node.step(with_command(24000, 14, 42));
  EXPECT_EQ(node.counters().invalid, 1u);
  EXPECT_EQ(bad.executing, gait::StepCommand::kStop);
  EXPECT_EQ(node.counters().commands, 2u);
}

TEST(MotionNode, SequenceNumbersWrapAround) {
  MotionNode node(MotionConfig{});
  node.step(with_command(0, INT32_MAX - 1, 0));
  node.step(with_command(8000, INT32_MAX, 0));
  const MotionOutput o = node.step(with_command(16000, INT32_MIN, 3));  // the next one
  EXPECT_EQ(o.executing, gait::StepCommand::kTurnLeft);
  EXPECT_EQ(node.counters().lost, 0u);
  EXPECT_EQ(node.counters().reordered, 0u);
  node.step(with_command(24000, INT32_MIN + 3, 3));  // two lost across nothing special
  EXPECT_EQ(node.counters().lost, 2u);
}

TEST(MotionNode, ARestartedSenderIsFollowedAfterASilence) {
  MotionConfig cfg;
  MotionNode node(cfg);
  node.step(with_command(0, 5000, 0));
  // Within the timeout an older number is reordering...
  node.step(with_command(8000, 0, 3));
  EXPECT_EQ(node.counters().reordered, 1u);
  // ...after a silence longer than the timeout it is a new stream.
  const int64_t later = cfg.command_timeout_us + 100'000;
  const MotionOutput o = node.step(with_command(later, 0, 3));
  EXPECT_EQ(node.counters().restarts, 1u);
  EXPECT_EQ(o.executing, gait::StepCommand::kTurnLeft);
  EXPECT_FALSE(o.watchdog_stopped);
  EXPECT_EQ(node.step(with_command(later + 8000, 1, 0)).executing, gait::StepCommand::kMoveForward);
  EXPECT_EQ(node.counters().lost, 0u);
}

TEST(MotionNode, TickAllocatesNothing) {
  MotionNode node(MotionConfig{});
  quadfuzz::test::AllocCounter::start();
  for (int k = 0; k < 3000; ++k)
    node.step(k % 50 == 0 ? with_command(k * 8000, k, static_cast<int8_t>(k % 9)) : at(k * 8000));
  EXPECT_EQ(quadfuzz::test::AllocCounter::stop(), 0u);
}

TEST(ActuationDelay, ExecutesEachDecisionTheGivenNumberOfStepsLater) {
  using gait::StepCommand;
  const StepCommand seq[] = {StepCommand::kMoveForward, StepCommand::kTurnLeft,
                             StepCommand::kBackward, StepCommand::kSideLeft,
                             StepCommand::kTurnRight};
  for (int d = 0; d <= 3; ++d) {
    ActuationDelay delay(d);
    for (int k = 0; k < 5; ++k) {
      // due(i): what the next pushes will return, the decisions still waiting, in order.
      for (int i = 0; i < d; ++i)
        EXPECT_EQ(delay.due(i), k + i < d ? StepCommand::kStop : seq[k + i - d])
            << "delay " << d << " step " << k << " due " << i;
      const StepCommand executed = delay.push(seq[k]);
      EXPECT_EQ(executed, k < d ? StepCommand::kStop : seq[k - d])
          << "delay " << d << " step " << k;
    }
  }
  EXPECT_EQ(ActuationDelay(99).steps(), ActuationDelay::kMaxSteps);
  EXPECT_EQ(ActuationDelay(-1).steps(), 0);
}

TEST(MotionConfig, ValidationReportsBadConfiguration) {
  MotionConfig c;
  EXPECT_TRUE(c.validate().empty());
  c.command_timeout_us = 0;
  c.gait.cycle_ticks = 2;
  const auto e = c.validate();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "gait.cycle_ticks: expected >= 4 ticks");
  EXPECT_EQ(e[1], "motion.command_timeout_us: expected > 0 us");
}

}  // namespace
}  // namespace quadfuzz::runtime
