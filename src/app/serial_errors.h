#pragma once
// The exit codes of the commands that run without MPI (sid campaign, fit, report; README "Exit codes"): bad
// input (ConfigError) 2, any other failure 1, each printed once with the command's name.
#include <exception>
#include <iostream>

#include "io/config.h"

namespace sid {

template <class Body>
int run_serial_command(const char* command, Body&& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << command << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << command << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace sid
