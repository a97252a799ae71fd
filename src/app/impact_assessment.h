#pragma once
// What an impact run's measurements mean against the paper's theory (docs/measurements.md): the theory's
// predictions for this run's material, v0 and measured phi0 (F_m,3D, delta_m, delta_0(z) per sensor row, c0,
// z_LD, R_c: src/theory) beside the measured values, the validity lines (dt / tau_c, v_m against L_e,
// delta_m / R, overlaps above 1 % R, lost grains: pass / warn) and the regime (gentle / energetic,
// outbursts).
#include <cstdint>
#include <nlohmann/json.hpp>

#include "io/config.h"

namespace sid {

// `results`: impact_summary's object (sensors, dilation); `lost`: grains lost from the domain (not movers).
nlohmann::json assess_impact(const RunConfig& cfg, const nlohmann::json& results, std::int64_t lost);

}  // namespace sid
