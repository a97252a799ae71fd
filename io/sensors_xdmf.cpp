#include "io/sensors_xdmf.h"

#include <fstream>
#include <stdexcept>

namespace sid {

void write_sensors_xdmf(const std::string& path, const std::string& h5_name, int columns, int rows,
                        const std::vector<std::string>& fields) {
  const long cells = static_cast<long>(columns) * rows, points = static_cast<long>(columns + 1) * (rows + 1);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream x(tmp);
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n  <Grid Name=\"sensors\" "
         "GridType=\"Uniform\">\n"
      << "   <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << cells << "\">\n"
      << "    <DataItem Dimensions=\"" << cells << " 4\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
      << h5_name << ":/xdmf/quads</DataItem>\n   </Topology>\n"
      << "   <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"" << points
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name
      << ":/xdmf/points</DataItem>\n   </Geometry>\n";
    // [column][row] in C order is the quads' order (cell c * rows + r).
    for (const std::string& f : fields)
      x << "   <Attribute Name=\"" << f << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n    <DataItem "
        << "Dimensions=\"" << columns << " " << rows
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/sensors/" << f
        << "</DataItem>\n   </Attribute>\n";
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!x) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace sid
