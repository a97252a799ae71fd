#pragma once
// The wavefront force, overlap and speed as the paper's fits used them (eq. 12's C_1, the validity table's
// F_m), read from the authors' analysis script (efrizz-umd/SID_runout,
// HarvestAndPlotFun_production_loadonly.m: Fmag_shocktrack_pos, F_forcetrack_mean_vsdepth; comp script:
// store_F_SW_avg). There, per sensor, the value is the maximum over the whole run of the sensor's mean |F|
// (mean overlap, mean speed); per lateral column c = 3 .. Z-2 (1-based, Z = the number of depth rows) the
// mean over the depth rows but the 3 at the floor; F_m = the mean over a vector of Z entries of which the 4
// unused ones stay 0. The script indexes the lateral column with the depth-row count, so the columns are the
// first ones from the piston wall (8 R to 4 (Z-2) R at the 4 R pitch: the blast-loading zone on the paper's
// 160 R bed), not the middle of the channel, and its "vs depth" curves run along the channel. Pure function
// of a SensorRecord.
#include <nlohmann/json.hpp>

#include "sensors/sensor_record.h"
#include "sensors/wave_profiles.h"

namespace sid {

struct PaperWavefront {
  int depth_rows = 0;                       // Z of the rule
  int first_column = -1, last_column = -1;  // 0-based, inclusive: the columns that had a value
  double x_from_R = 0, x_to_R = 0;          // their centres from x_lo, in R
  double F_m = 0, delta_m = 0, v_m = 0;     // the script's means over Z entries (the published numbers)
  Spread F_columns, delta_m_columns, v_m_columns;  // over the used columns only (no empty entries)
  bool ok() const { return F_columns.n > 0; }
};

// depth_rows: Z of the rule; 0 = this grid's rows (the script on this bed). The paper's 160 R bed at 4 R
// pitch has Z = 40: pass it to read the same columns (8 R .. 152 R) on a bed of another depth.
PaperWavefront paper_wavefront(const SensorRecord& rec, int depth_rows = 0);
nlohmann::json to_json(const PaperWavefront& p);

}  // namespace sid
