#pragma once
// A command's output directory: a new run never writes into an earlier run's files unless told to
// (--overwrite), and an existing run is left untouched until the new one has passed its setup.
#include <mpi.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sid {

// The files of DIR that belong to an earlier sid run (config.toml, summary.json, checkpoints/, outputs),
// relative to DIR; empty when DIR is missing, empty, or holds none of them.
std::vector<std::string> earlier_run_files(const std::filesystem::path& dir);

// Collective. A ConfigError on every rank when DIR holds an earlier run and `overwrite` is false: the
// message names the files and says how to continue, replace or move aside. Rank 0 looks, all agree.
void refuse_earlier_run(const std::filesystem::path& dir, bool overwrite, MPI_Comm comm);

// Rank 0: removes the earlier run's files (only those; anything else in DIR stays) and creates DIR.
void clear_earlier_run(const std::filesystem::path& dir);

}  // namespace sid
