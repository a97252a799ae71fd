#pragma once
// `sid report CAMPAIGN_DIR [-o OUT]`: collect, fit (OUT/fit.{txt,csv,json}), then the figures and
// OUT/report.md drawn by tools/plot/campaign_report.py with Debian's python3 + matplotlib (docs/campaigns.md
// "report").

namespace sid {

// The command (no MPI): 0 when the page is written, 1 when the figures failed, 2 for bad input.
int report_main(int argc, char** argv);

}  // namespace sid
