#pragma once
#include <string>
#include <vector>

namespace poroheart {

// Runs the sub-command in args[0] with its arguments; returns the exit code.
// Bad arguments throw InputError.
int dispatch(const std::vector<std::string>& args);

}  // namespace poroheart
