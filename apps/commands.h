#pragma once

#include <string>
#include <vector>

namespace workcell::cli {

/// `workcell hpa MODEL [options]`: returns the exit code. @throws InputError on bad input.
int RunHpa(const std::vector<std::string>& args);
/// `workcell check SCENE [--out DIR]`: 0 all inside, 1 some outside. @throws InputError.
int RunCheck(const std::vector<std::string>& args);
/// `workcell place SCENE [--out DIR]`: 0 feasible, 1 infeasible. @throws InputError.
int RunPlace(const std::vector<std::string>& args);
/// `workcell fk MODEL --joints q1,...,q6 [--deg]`. @throws InputError on bad input.
int RunFk(const std::vector<std::string>& args);

}  // namespace workcell::cli
