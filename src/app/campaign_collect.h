#pragma once
// `sid campaign status` and `collect`: the state of every task, and the runs' summaries in one table.
#include <filesystem>
#include <ostream>
#include <string>

namespace sid {

// One line per bed and run: state (pending, queued, running, requeued, cut, done, failed), attempts, the
// reason of a failure; then the counts. Returns the number of failed tasks.
int campaign_status(const std::filesystem::path& dir, std::ostream& os);

// DIR/results.csv (a row per run: id, bed, state, the swept values, then every scalar of its summary.json:
// the run's counters, [impact], sensors, dilation and assessment values, dotted names) and DIR/results.json
// (the same runs with their whole summaries). Returns the number of runs with results.
int collect_campaign(const std::filesystem::path& dir, std::ostream& os);

// A CSV cell: quoted (quotes doubled) when it holds a comma, a quote or a newline.
std::string csv_cell(const std::string& s);

}  // namespace sid
