#include "core/petsc_error.hpp"

#include <filesystem>

namespace poroheart {

std::string petsc_message(PetscErrorCode code) {
  const char* text = nullptr;
  char* specific = nullptr;
  PetscErrorMessage(code, &text, &specific);
  std::string message = "PETSc error " + std::to_string(code);
  if (text) message += std::string(": ") + text;
  if (specific && *specific) message += std::string(": ") + specific;
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return message;
}

void throw_petsc_failure(PetscErrorCode code, const char* call, const char* file, int line) {
  const std::string where = std::filesystem::path(file).filename().string() + ":" + std::to_string(line);
  throw PetscFailure(where + ": " + call + ": " + petsc_message(code));
}

}  // namespace poroheart
