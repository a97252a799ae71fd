#pragma once
// sensors.xdmf2: an XDMF 2 sidecar so ParaView opens sensors.h5 as a grid of quadrilateral cells (one per
// sensor, in the x-z plane at y = 0) carrying every /sensors/<name> array as a cell field.
#include <string>
#include <vector>

namespace sid {

// h5_name: the sensors file's name relative to the sidecar; cells = columns x rows; fields: the names of the
// [column][row] datasets under /sensors. The mesh is /xdmf/points and /xdmf/quads of the same file.
void write_sensors_xdmf(const std::string& path, const std::string& h5_name, int columns, int rows,
                        const std::vector<std::string>& fields);

}  // namespace sid
