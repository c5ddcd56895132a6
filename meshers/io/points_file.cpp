#include "meshers/io/points_file.hpp"

#include <cmath>
#include <exception>
#include <fstream>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/parse_number.hpp"

namespace certimesh {

std::vector<Vec3d> read_points_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open points file");
  std::vector<Vec3d> pts;
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::string tok[4];
    int n = 0;
    while (n < 4 && ss >> tok[n]) ++n;
    if (n == 0) continue;
    if (n != 3) throw InputError(path + ":" + std::to_string(no) + ": expected three coordinates 'x y z'");
    Vec3d p;
    for (int a = 0; a < 3; ++a) {
      const std::optional<double> v = parse_double(tok[a]);
      if (!v) throw InputError(path + ":" + std::to_string(no) + ": '" + tok[a] + "' is not a number");
      if (!std::isfinite(*v)) throw InputError(path + ":" + std::to_string(no) + ": coordinate '" + tok[a] + "' is not finite");
      p[a] = *v;
    }
    pts.push_back(p);
  }
  return pts;
}

}  // namespace certimesh
