// internal::Lookahead: the turns' results are those of running each job at its turn, whatever
// the workers and the window (a result of a lower key serving a turn only when asked); a job's
// error comes back at its turn; runs no turn takes end.
#include "lookahead.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace workcell::placement::internal {
namespace {

// A job's result depends on its key, so that a run started with a stale key would show.
double Value(int j, double key) { return (j * 37 % 11) + 0.25 * key; }

// The turns' rule: job j is skipped once the best result so far reaches 9 and j is a multiple
// of 3; its key is the best so far; a result above 5 becomes the best.
struct Turns {
  double best = 0.0;
  bool Skipped(int j) const { return best >= 9.0 && j % 3 == 0; }
};

std::vector<double> Sequential(int n) {
  Turns turns;
  std::vector<double> taken;
  for (int j = 0; j < n; ++j) {
    if (turns.Skipped(j)) continue;
    const double result = Value(j, turns.best);
    taken.push_back(result);
    if (result > 5.0) turns.best = std::max(turns.best, result);
  }
  return taken;
}

std::vector<double> Ahead(int n, int workers, int window, std::atomic<int>* runs) {
  Turns turns;
  Lookahead<double> lookahead(
      n, workers, window,
      [&](int j) -> std::optional<double> {
        if (turns.Skipped(j)) return std::nullopt;
        return turns.best;
      },
      [&](int j, double key, bool, const std::atomic<bool>*) {
        ++*runs;
        // Uneven durations, so that the workers finish out of order.
        std::this_thread::sleep_for(std::chrono::microseconds(50 * (j % 4)));
        return Value(j, key);
      });
  std::vector<double> taken;
  for (int j = 0; j < n; ++j) {
    if (turns.Skipped(j)) continue;
    const double result = lookahead.Take(j, turns.best);
    taken.push_back(result);
    lookahead.Update([&] {
      if (result > 5.0) turns.best = std::max(turns.best, result);
    });
  }
  return taken;
}

TEST(LookaheadTest, TheTurnsTakeWhatRunningEachJobAtItsTurnGives) {
  constexpr int kJobs = 60;
  const std::vector<double> expected = Sequential(kJobs);
  ASSERT_GT(expected.size(), 20u);
  for (const int workers : {0, 1, 2, 3}) {
    for (const int window : {1, 2, 6}) {
      std::atomic<int> runs{0};
      EXPECT_EQ(Ahead(kJobs, workers, window, &runs), expected)
          << workers << " workers, window " << window;
      // Every turn that runs ran at least once; stale keys ran again.
      EXPECT_GE(runs.load(), static_cast<int>(expected.size()));
    }
  }
}

TEST(LookaheadTest, ALowerKeysResultServesAHigherTurnOnlyWhenAsked) {
  // Each job reports the key it ran with; the turns' keys rise, so that runs ahead go stale.
  for (const bool lower_serves : {false, true}) {
    for (const int workers : {0, 2}) {
      double key_now = 0.0;
      Lookahead<double> lookahead(
          12, workers, 4, [&](int) -> std::optional<double> { return key_now; },
          [](int, double key, bool, const std::atomic<bool>*) {
            std::this_thread::sleep_for(std::chrono::microseconds(300));
            return key;
          },
          lower_serves);
      for (int t = 0; t < 12; ++t) {
        const double key = t / 3;  // 0, 0, 0, 1, 1, 1, ...
        lookahead.Update([&] { key_now = key; });
        const double ran = lookahead.Take(t, key);
        if (lower_serves) {
          EXPECT_LE(ran, key) << "turn " << t;
        } else {
          EXPECT_EQ(ran, key) << "turn " << t;
        }
      }
    }
  }
}

TEST(LookaheadTest, AJobsErrorComesBackAtItsTurn) {
  Lookahead<int> lookahead(
      4, 2, 4, [](int) -> std::optional<double> { return 0.0; },
      [](int j, double, bool, const std::atomic<bool>*) {
        if (j == 2) throw std::runtime_error("job 2");
        return j;
      });
  EXPECT_EQ(lookahead.Take(0, 0.0), 0);
  EXPECT_EQ(lookahead.Take(1, 0.0), 1);
  EXPECT_THROW(lookahead.Take(2, 0.0), std::runtime_error);
  EXPECT_EQ(lookahead.Take(3, 0.0), 3);
}

TEST(LookaheadTest, RunsThatNoTurnTakesAreCancelled) {
  std::atomic<int> started{0}, cancelled{0};
  {
    Lookahead<int> lookahead(
        8, 2, 8, [](int) -> std::optional<double> { return 0.0; },
        [&](int j, double, bool current, const std::atomic<bool>* cancel) {
          const auto end = std::chrono::steady_clock::now() + std::chrono::minutes(1);
          if (j == 0) {
            EXPECT_TRUE(current);
            // Its turn ends once a run ahead is under way.
            while (started.load() == 0 && std::chrono::steady_clock::now() < end) {
              std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            return 0;
          }
          ++started;
          // The others wait for the cancellation (a minute at most, then fail).
          while (!cancel->load() && std::chrono::steady_clock::now() < end) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
          if (cancel->load()) ++cancelled;
          return j;
        });
    EXPECT_EQ(lookahead.Take(0, 0.0), 0);
  }
  EXPECT_GE(cancelled.load(), 1);
}

}  // namespace
}  // namespace workcell::placement::internal
