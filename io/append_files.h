#pragma once
// Appended outputs (thermo.csv, a multi-frame dump) made consistent with the checkpoint a run resumes from:
// everything after its step, and anything cut short by a kill, is cut off, so the resumed run appends the
// rows and frames that follow, exactly once and in order.
#include <cstdint>
#include <string>

namespace sid {

// Keeps `header` and the complete rows of the CSV at `path` whose first field (the step) is at most `step`,
// up to the first that is not; writes the header alone when the file is missing, empty or headless.
// Returns how many rows were cut (for the resume message).
std::uint64_t cut_csv_after_step(const std::string& path, std::uint64_t step, const std::string& header);

// Keeps the complete frames of the LIGGGHTS dump at `path` whose timestep is at most `step`, up to the first
// that is not. Returns how many frames (whole or partial) were cut. A missing file stays missing.
std::uint64_t cut_dump_after_step(const std::string& path, std::uint64_t step);

}  // namespace sid
