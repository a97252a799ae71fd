#pragma once
// The exit codes of every command (README "Exit codes"), in one place: 2 bad input (raised alike on every
// rank, reported once), 3 a lost or non-finite particle, 1 anything else (the other ranks may be waiting in a
// collective, so more than one rank aborts the job).
#include <mpi.h>

#include <exception>
#include <iostream>
#include <string>

#include "engine/simulation.h"
#include "io/config.h"

namespace sid {

template <class Body>
int run_reporting_errors(MPI_Comm comm, Body&& body) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  try {
    return body();
  } catch (const ConfigError& e) {
    if (rank == 0) std::cerr << "sid: error: " << e.what() << "\n";
    return 2;
  } catch (const LostParticleError& e) {
    // Raised on every rank together; the rank that lost the particle knows which one.
    if (std::string(e.what()).rfind("particle ", 0) == 0) std::cerr << "sid: error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "sid: error (rank " << rank << "): " << e.what() << "\n";
    if (ranks > 1) MPI_Abort(comm, 1);
    return 1;
  }
}

}  // namespace sid
