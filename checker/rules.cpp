#include "checker/rules.hpp"

#include <stdexcept>

namespace certimesh::check {

const Table31Row& table31(int row) {
  static const Table31Row rows[kTable31Rows] = {
      {0.26649, 0.36918, false, false}, {0.28511, 0.39882, false, false}, {0.24999, 0.40173, false, false}, {0.24999, 0.41189, false, false},
      {0.24999, 0.42978, true, false},  {0.21509, 0.35900, false, true},  {0.22383, 0.39700, false, true},  {0.22385, 0.40501, true, true},
      {0.23926, 0.27376, false, false}, {0.23463, 0.29505, true, false},  {0.36378, 0.33951, false, false}, {0.24999, 0.35464, false, false},
      {0.23573, 0.5, true, false},
      {0.225705, 0.395125, false, true},  // row 14: certimesh's
  };
  if (row < 1 || row > kTable31Rows) throw std::out_of_range("Table 3.1 has rows 1..13, certimesh's row 14");
  return rows[row - 1];
}

}  // namespace certimesh::check
