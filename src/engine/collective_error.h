#pragma once
// An error every rank raises together, at the same point, from the same global numbers (a stage that did not
// reach its end within its limit, a collective measurement that cannot be made): one rank reports it and
// every rank exits with `code`, with no MPI_Abort (app/command_errors.h). An error that may come from one
// rank alone must not use it: the others would wait in a collective.
#include <stdexcept>
#include <string>

namespace sid {

struct CollectiveError : std::runtime_error {
  explicit CollectiveError(const std::string& what, int exit_code = 1)
      : std::runtime_error(what), code(exit_code) {}
  int code;
};

}  // namespace sid
