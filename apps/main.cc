// workcell: the command-line front end. Each subcommand parses its arguments (CLI11) and calls
// the libraries. Exit codes: 0 and 1 are results (see each command), 2 bad input (a file, a flag,
// a value), 3 an internal error.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command_line.h"
#include "commands.h"
#include "interrupt.h"
#include "workcell/common/input_error.h"

namespace {

using workcell::cli::CheckArguments;

// The subcommand the arguments chose, else the top level.
const CLI::App& Chosen(const CLI::App& workcell) {
  const std::vector<CLI::App*> chosen = workcell.get_subcommands();
  return chosen.empty() ? workcell : *chosen.front();
}

// Parses the arguments and runs the chosen command.
// @throws InputError, CLI::ParseError (CLI::CallForHelp and CLI::CallForVersion too).
int Run(CLI::App& workcell, const std::vector<workcell::cli::Command>& commands, int argc,
        char** argv) {
  try {
    workcell.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) {  // not --help or --version: unknown arguments are named first
      CheckArguments(workcell);
      CheckArguments(Chosen(workcell));
    }
    throw;
  }
  for (const workcell::cli::Command& command : commands) {
    if (&Chosen(workcell) == command.app) {
      CheckArguments(workcell);
      CheckArguments(*command.app);
      return command.run();
    }
  }
  // No command: `workcell help` asks for the usage; nothing at all is an error.
  const std::vector<std::string> rest = workcell.remaining();
  if (rest.size() == 1 && rest.front() == "help") {
    std::cout << workcell.help();
    return 0;
  }
  CheckArguments(workcell);
  std::cerr << workcell.help();
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  workcell::cli::InstallInterruptHandlers();
  CLI::App workcell("", "workcell");
  // Messages start with the command: "workcell hpa: error: ".
  auto name = [&] { return workcell::cli::CommandName(Chosen(workcell)); };
  try {
    workcell::cli::SetUpCommand(
        &workcell, "Lays out industrial robot cells around a robot's High Performance Area (HPA).");
    workcell.require_subcommand(0, 1);
    const std::vector<workcell::cli::Command> commands = {
        workcell::cli::AddHpaCommand(&workcell), workcell::cli::AddFkCommand(&workcell),
        workcell::cli::AddCheckCommand(&workcell), workcell::cli::AddPlaceCommand(&workcell)};
    // After the commands: CLI11 hands a command its parent's footer.
    workcell.footer("Run 'workcell COMMAND --help' for a command's options.");
    return Run(workcell, commands, argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << workcell.help();  // CLI11 hands it to the chosen subcommand
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << name() << ": error: " << workcell::cli::ParseErrorMessage(Chosen(workcell), e)
              << "\n";
    return 2;
  } catch (const workcell::InputError& e) {
    std::cerr << name() << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << name() << ": error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << name() << ": internal error: " << e.what() << "\n";
    return 3;
  }
}
