// The run's thread count chosen as it goes (thread_governor.hpp), fed step times and a
// machine's idle time: it starts on one thread, tries all threads only where a core is
// free, keeps the faster count until the next check, changes its mind when the machine
// does, and leaves a pinned or one-core run alone.
#include "wcmps/thread_governor.hpp"

#include <gtest/gtest.h>

#include <memory>

using namespace wcmps;

namespace {

// A machine of two cores whose clocks advance with the steps fed.
struct Machine {
  double wall = 0.0, idle = 0.0;
  double freeCores = 1.0;  // idle cores beside a run on one thread
  bool idleKnown = true;
};

GovernorClocks clocksOf(const std::shared_ptr<Machine>& m) {
  return {[m] { return m->wall; }, [m] { return m->idleKnown ? m->idle : -1.0; }};
}

// Steps the governor with a step time per thread count; returns the counts it ran with.
std::vector<int> drive(ThreadGovernor& g, Machine& m, long steps, double onMost, double onOne) {
  std::vector<int> used;
  for (long s = 0; s < steps; ++s) {
    const int t = g.threads();
    used.push_back(t);
    const double seconds = t == 1 ? onOne : onMost;
    m.wall += seconds;
    m.idle += (t == 1 ? m.freeCores : std::max(0.0, m.freeCores - 1.0)) * seconds;
    g.record(seconds);
  }
  return used;
}

}  // namespace

TEST(ThreadGovernor, StartsOnOneAndStaysThereWhenNoCoreIsFree) {
  auto m = std::make_shared<Machine>();
  m->freeCores = 0.05;  // another process on the second core
  ThreadGovernor g(2, true, 4, 20, clocksOf(m));
  // Steps of 30 ms: the first check's window (4 steps, 0.12 s) finds no free core.
  std::vector<int> used = drive(g, *m, 40, 60e-3, 30e-3);
  EXPECT_EQ(used, std::vector<int>(40, 1)) << "never a step on two threads";
  EXPECT_EQ(g.checks(), 2);
  EXPECT_EQ(g.probes(), 0);
  EXPECT_NEAR(g.lastIdleCores(), 0.05, 1e-9);
  // The core frees up: the next check tries two threads, and keeps them (15 ms a step).
  m->freeCores = 1.0;
  used = drive(g, *m, 40, 15e-3, 30e-3);
  EXPECT_EQ(g.probes(), 1);
  EXPECT_EQ(g.threads(), 2);
  EXPECT_NEAR(g.lastRatio(), 0.5, 1e-12);
}

TEST(ThreadGovernor, TimesAllThreadsAgainstOneWhereACoreIsFree) {
  auto m = std::make_shared<Machine>();
  ThreadGovernor g(2, true, 4, 20, clocksOf(m));
  // Free but slower on two (a memory-bound case): 4 on one, 4 on two, then one.
  std::vector<int> used = drive(g, *m, 4 + 4 + 4, 45e-3, 30e-3);
  EXPECT_EQ(std::vector<int>(used.begin(), used.begin() + 4), std::vector<int>(4, 1));
  EXPECT_EQ(std::vector<int>(used.begin() + 4, used.begin() + 8), std::vector<int>(4, 2));
  EXPECT_EQ(std::vector<int>(used.begin() + 8, used.end()), std::vector<int>(4, 1));
  EXPECT_EQ(g.probes(), 1);
  EXPECT_NEAR(g.lastRatio(), 1.5, 1e-12);
  EXPECT_NEAR(g.lastIdleCores(), 1.0, 1e-9);
  // Faster on two: kept until the next check, whose window on one costs its steps only.
  ThreadGovernor h(2, true, 4, 20, clocksOf(m));
  (void)drive(h, *m, 200, 15e-3, 30e-3);
  EXPECT_EQ(h.threads(), 2);
  EXPECT_GE(h.probes(), 6);
  EXPECT_EQ(h.stepsOnOne(), 4 * h.checks());
}

TEST(ThreadGovernor, TheWindowOnOneLastsLongEnoughToReadTheIdleTime) {
  auto m = std::make_shared<Machine>();
  m->freeCores = 0.0;
  ThreadGovernor g(2, true, 4, 1000, clocksOf(m));
  // 1 ms steps: the check waits for kIdleWindowSeconds of them.
  (void)drive(g, *m, 99, 2e-3, 1e-3);
  EXPECT_EQ(g.checks(), 0);
  (void)drive(g, *m, 2, 2e-3, 1e-3);
  EXPECT_EQ(g.checks(), 1);
  EXPECT_EQ(g.threads(), 1);
}

TEST(ThreadGovernor, WithoutAnIdleClockTimingAloneDecides) {
  auto m = std::make_shared<Machine>();
  m->idleKnown = false;
  m->freeCores = 0.0;
  ThreadGovernor g(2, true, 4, 20, clocksOf(m));
  (void)drive(g, *m, 12, 60e-3, 30e-3);
  EXPECT_EQ(g.probes(), 1);
  EXPECT_EQ(g.threads(), 1);
  EXPECT_LT(g.lastIdleCores(), 0.0);
}

TEST(ThreadGovernor, APinnedOrOneCoreRunIsLeftAlone) {
  for (const int most : {1, 2}) {
    auto m = std::make_shared<Machine>();
    ThreadGovernor g(most, most == 1, 15, 1500, clocksOf(m));  // one core choosing; two threads pinned
    const std::vector<int> used = drive(g, *m, 5000, 1.0, 1e-9);
    EXPECT_EQ(used, std::vector<int>(5000, most)) << most;
    EXPECT_EQ(g.checks(), 0);
    EXPECT_EQ(g.probes(), 0);
  }
}

TEST(ThreadGovernor, AMedianIgnoresASingleSlowStep) {
  // One 500 ms hiccup (a page fault, an output) in the window on all threads does not
  // send the run to one thread.
  auto m = std::make_shared<Machine>();
  ThreadGovernor g(2, true, 5, 1000, clocksOf(m));
  for (int s = 0; s < 5; ++s) {
    m->wall += 30e-3;
    m->idle += 30e-3;
    g.record(30e-3);
  }
  ASSERT_EQ(g.threads(), 2);
  for (double t : {15e-3, 500e-3, 15e-3, 15e-3, 15e-3}) {
    m->wall += t;
    g.record(t);
  }
  EXPECT_EQ(g.probes(), 1);
  EXPECT_EQ(g.threads(), 2);
}

TEST(ThreadGovernor, TheWindowOnOneOpensWithItsFirstTimedStep) {
  // A long set-up on all cores between the governor's construction and the first step (the
  // machine's idle time does not grow then) is not read as a busy machine.
  const int threadsBefore = omp_get_max_threads();  // timed() sets the count
  auto m = std::make_shared<Machine>();
  ThreadGovernor g(2, true, 4, 20, clocksOf(m));
  m->wall += 5.0;  // five seconds of set-up on both cores: no idle time
  for (int s = 0; s < 4; ++s)
    (void)g.timed([&] {
      m->wall += 30e-3;
      m->idle += 30e-3;  // the second core idle while the run steps on one
      return 0;
    });
  EXPECT_EQ(g.checks(), 1);
  EXPECT_NEAR(g.lastIdleCores(), 1.0, 1e-9);
  EXPECT_EQ(g.threads(), 2) << "the probe on all threads, since a core was free";
  omp_set_num_threads(threadsBefore);
}

TEST(ThreadGovernor, TheSystemClocksRead) {
  const GovernorClocks c = systemClocks();
  EXPECT_GT(c.wall(), 0.0);
  EXPECT_GE(c.idle(), 0.0) << "/proc/stat's cpu line";
}
