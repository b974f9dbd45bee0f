#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace workcell::cli {

/// A subcommand of `workcell`: `app` is its CLI11 command, added to the top level with its
/// options bound to values the command owns; `run` does the work once the command line has been
/// parsed and returns the exit code. `run` @throws InputError on bad input.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// `workcell hpa MODEL [options]`: 0 (an empty profile too).
Command AddHpaCommand(CLI::App* workcell);
/// `workcell fk MODEL --joints q1,...,q6 [options]`: 0.
Command AddFkCommand(CLI::App* workcell);
/// `workcell check SCENE [options]`: 0 every path point inside, 1 some outside.
Command AddCheckCommand(CLI::App* workcell);
/// `workcell place SCENE [options]`: 0 feasible, 1 none found.
Command AddPlaceCommand(CLI::App* workcell);

}  // namespace workcell::cli
