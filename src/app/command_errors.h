#pragma once
// The exit codes of every command (README "Exit codes"), in one place, and the one rule for errors under MPI:
// an error raised alike on every rank (ConfigError: bad input, 2; CollectiveError: e.g. a preparation that
// did not settle within max_steps, its code, 1) is printed once by rank 0 and every rank returns its code; a
// lost or non-finite particle (3) is printed by the rank that knows which; anything else may come from one
// rank while the others wait in a collective, so it names its rank and aborts the job on several ranks.
#include <mpi.h>

#include <exception>
#include <iostream>
#include <string>

#include "engine/collective_error.h"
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
  } catch (const CollectiveError& e) {
    if (rank == 0) std::cerr << "sid: error: " << e.what() << "\n";
    return e.code;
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

// A serial command (sid measure, sid predict) started on several ranks: rank 0 runs it, so its files are
// written and its messages printed once, and every rank exits with its code.
template <class Body>
int on_rank_zero(MPI_Comm comm, Body&& body) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int rc = rank == 0 ? body() : 0;
  MPI_Bcast(&rc, 1, MPI_INT, 0, comm);
  return rc;
}

}  // namespace sid
