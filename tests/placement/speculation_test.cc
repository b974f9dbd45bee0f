// internal::Speculation: every answer is a run at a bar no higher than the one asked, so the
// caller's decisions are those of running each request when asked, whatever the workers and
// whatever it expected; a cancelled run is never an answer; a run's error comes back when asked.
#include "speculation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

namespace workcell::placement::internal {
namespace {

// A run's result: what an execution against a bar gives, its value whatever the bar when it
// reaches it (`reached`), and nothing usable when cancelled part way.
struct Outcome {
  bool reached = false;
  double value = 0.0;
  bool complete = true;
};

double ValueAt(const std::vector<double>& u) { return std::fmod(7.3 * u[0] + 3.1 * u[1], 1.0); }

Outcome Job(const std::vector<double>& u, double bar, const std::atomic<bool>* cancel) {
  // Uneven durations, so that runs ahead finish out of order and some are cancelled running.
  const int steps = 1 + static_cast<int>(10 * u[0]) % 4;
  for (int s = 0; s < steps; ++s) {
    if (cancel->load()) return {false, -1.0, false};
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  const double v = ValueAt(u);
  return {v >= bar, v >= bar ? v : -1.0, true};
}

// A walk that asks points one by one, its bar the best value it has seen, and before each asks
// says which it expects next: the next two points of the walk and one it will never ask.
std::vector<double> Walk(int workers, std::atomic<int>* runs, bool* incomplete_seen) {
  Speculation<Outcome> speculation(
      workers, [&](const std::vector<double>& u, double bar, bool, const std::atomic<bool>* c) {
        ++*runs;
        return Job(u, bar, c);
      });
  auto point = [](int k) {
    // Points come back: k and k + 5 share their first coordinate's value class.
    return std::vector<double>{0.05 * (k % 7), 0.11 * (k % 5)};
  };
  double best = 0.0;
  std::vector<double> decisions;
  for (int k = 0; k < 40; ++k) {
    speculation.Expect(
        {{point(k), best}, {point(k + 1), best}, {{0.99, 0.99}, best}, {point(k + 2), best}});
    const Outcome o = speculation.Get(point(k), best);
    if (!o.complete) *incomplete_seen = true;
    const bool improves = o.reached && o.value > best;
    decisions.push_back(improves ? o.value : -1.0);
    if (improves) best = o.value;
  }
  speculation.Expect({});
  return decisions;
}

TEST(SpeculationTest, DecisionsAreThoseOfRunningEachWhenAsked) {
  // Sequential: each point run when asked, against the bar of the moment.
  std::vector<double> expected;
  double best = 0.0;
  for (int k = 0; k < 40; ++k) {
    const std::vector<double> u{0.05 * (k % 7), 0.11 * (k % 5)};
    const double v = ValueAt(u);
    const bool improves = v >= best && v > best;
    expected.push_back(improves ? v : -1.0);
    if (improves) best = v;
  }
  for (int workers = 0; workers <= 3; ++workers) {
    std::atomic<int> runs{0};
    bool incomplete = false;
    EXPECT_EQ(Walk(workers, &runs, &incomplete), expected) << workers << " workers";
    EXPECT_FALSE(incomplete) << "a cancelled run was given as an answer";
    // The points repeat (7 x 5 distinct), so runs at a lower bar answer later asks.
    if (workers == 0) EXPECT_LT(runs.load(), 40);
  }
}

TEST(SpeculationTest, ARunsErrorComesBackWhenAsked) {
  for (int workers = 0; workers <= 2; ++workers) {
    Speculation<int> speculation(
        workers, [](const std::vector<double>& u, double, bool, const std::atomic<bool>*) -> int {
          if (u[0] > 0.5) throw std::runtime_error("bad point");
          return 1;
        });
    speculation.Expect({{{0.9}, 0.0}, {{0.1}, 0.0}});
    EXPECT_EQ(speculation.Get({0.1}, 0.0), 1);
    EXPECT_THROW(speculation.Get({0.9}, 0.0), std::runtime_error);
  }
}

TEST(SpeculationTest, ARunAtAHigherBarDoesNotAnswerALowerOne) {
  std::atomic<int> runs{0};
  Speculation<double> speculation(
      0, [&](const std::vector<double>&, double bar, bool, const std::atomic<bool>*) {
        ++runs;
        return bar;
      });
  EXPECT_EQ(speculation.Get({0.5}, 0.7), 0.7);
  EXPECT_EQ(speculation.Get({0.5}, 0.9), 0.7);  // the run at 0.7 answers 0.9
  EXPECT_EQ(speculation.Get({0.5}, 0.2), 0.2);  // not the other way
  EXPECT_EQ(runs.load(), 2);
}

}  // namespace
}  // namespace workcell::placement::internal
