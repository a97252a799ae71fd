#pragma once
// sensors.h5: what the sensor grid of an impact run measured, per sensor and per depth row (layout in
// docs/measurements.md). Written by rank 0 alone: the detectors live there.
#include <string>

#include "sensors/sensor_record.h"

namespace sid {

void write_sensors_file(const std::string& path, const SensorRecord& sensors, double v0);

}  // namespace sid
