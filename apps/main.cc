// workcell: the command-line front end. Each subcommand parses its arguments and calls the
// libraries; bad input ends with the message on stderr and exit code 2.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "workcell/common/input_error.h"

namespace {

constexpr const char* kUsage =
    "usage: workcell COMMAND [ARGS]\n"
    "\n"
    "Lays out industrial robot cells around a robot's High Performance Area (HPA).\n"
    "\n"
    "commands:\n"
    "  hpa MODEL   compute the HPA profile(s) of a 6R robot: hpa.json, hpa.svg, boundary CSVs\n"
    "  fk MODEL    forward kinematics, Jacobian and performance indices at one joint vector\n"
    "  check SCENE do the scene's workpiece paths lie in the revolved HPA region?\n"
    "  place SCENE place the workpiece or the robot base so that they do, without collisions\n"
    "\n"
    "Run 'workcell COMMAND --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = all.front();
  const std::vector<std::string> args(all.begin() + 1, all.end());
  try {
    if (command == "-h" || command == "--help" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "hpa") return workcell::cli::RunHpa(args);
    if (command == "fk") return workcell::cli::RunFk(args);
    if (command == "check") return workcell::cli::RunCheck(args);
    if (command == "place") return workcell::cli::RunPlace(args);
    std::cerr << "workcell: unknown command '" << command
              << "' (expected hpa, fk, check or place)\n\n"
              << kUsage;
    return 2;
  } catch (const workcell::InputError& e) {
    std::cerr << "workcell " << command << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "workcell " << command << ": error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "workcell " << command << ": internal error: " << e.what() << "\n";
    return 3;
  }
}
