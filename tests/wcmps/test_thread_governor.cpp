// The run's thread count chosen as it goes (thread_governor.hpp), fed step times: it
// probes after the warm-up, keeps the faster count until the next probe, changes its mind
// when the machine does, and leaves a pinned or one-core run alone.
#include "wcmps/thread_governor.hpp"

#include <gtest/gtest.h>

using namespace wcmps;

namespace {
// Steps the governor with a step time per thread count; returns the counts it ran with.
std::vector<int> drive(ThreadGovernor& g, long steps, double onMost, double onOne) {
  std::vector<int> used;
  for (long s = 0; s < steps; ++s) {
    used.push_back(g.threads());
    g.record(g.threads() == 1 ? onOne : onMost);
  }
  return used;
}
}  // namespace

TEST(ThreadGovernor, DropsToOneThreadWhenOneIsFasterAndComesBack) {
  ThreadGovernor g(2, true, /*warmup*/ 3, /*window*/ 4, /*period*/ 20);
  // A busy second core: two threads take 3 ms a step, one 2 ms.
  std::vector<int> used = drive(g, 3 + 4 + 4, 3e-3, 2e-3);
  EXPECT_EQ(std::vector<int>(used.begin(), used.begin() + 7), std::vector<int>(7, 2));  // warm-up, then on all
  EXPECT_EQ(std::vector<int>(used.begin() + 7, used.end()), std::vector<int>(4, 1));    // then on one
  EXPECT_EQ(g.probes(), 1);
  EXPECT_EQ(g.threads(), 1);
  EXPECT_NEAR(g.lastRatio(), 1.5, 1e-12);
  used = drive(g, 19, 3e-3, 2e-3);
  EXPECT_EQ(used, std::vector<int>(19, 1));  // until the next probe
  // The other core is free again: two threads 1 ms.
  used = drive(g, 1 + 4 + 4, 1e-3, 2e-3);
  EXPECT_EQ(g.probes(), 2);
  EXPECT_EQ(g.threads(), 2);
  EXPECT_EQ(g.stepsOnOne(), 4 + 19 + 1 + 4);
}

TEST(ThreadGovernor, KeepsAllThreadsWhenTheyAreFaster) {
  ThreadGovernor g(2, true, 3, 4, 20);
  (void)drive(g, 100, 1e-3, 2e-3);
  EXPECT_EQ(g.threads(), 2);
  EXPECT_GE(g.probes(), 3);
  EXPECT_EQ(g.stepsOnOne(), 4 * g.probes());  // only the probes' own steps
}

TEST(ThreadGovernor, APinnedOrOneCoreRunIsLeftAlone) {
  for (const int most : {1, 2}) {
    ThreadGovernor g(most, most == 1);  // one core choosing; two threads pinned
    const std::vector<int> used = drive(g, 5000, 1.0, 1e-9);
    EXPECT_EQ(used, std::vector<int>(5000, most)) << most;
    EXPECT_EQ(g.probes(), 0);
  }
}

TEST(ThreadGovernor, AMedianIgnoresASingleSlowStep) {
  // One 50 ms hiccup (a page fault, an output) in the window on all threads does not
  // send the run to one thread.
  ThreadGovernor g(2, true, 0, 5, 1000);
  const double onMost[] = {1e-3, 50e-3, 1e-3, 1e-3, 1e-3};
  g.record(1e-3);  // the warm-up's one step
  for (double t : onMost) g.record(t);
  for (int s = 0; s < 5; ++s) g.record(2e-3);
  EXPECT_EQ(g.threads(), 2);
}
