#include "core/grid3.h"

#include <cmath>

namespace volohm::core {

double Move3::cost() const { return std::sqrt(static_cast<double>(axes())); }

const std::vector<Move3>& Moves3(bool with_diagonals) {
  static const auto make = [](int max_axes) {
    std::vector<Move3> moves;
    for (int axes = 1; axes <= max_axes; ++axes) {
      for (int dl = -1; dl <= 1; ++dl) {
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const Move3 m{dl, dr, dc};
            if (m.axes() == axes) moves.push_back(m);
          }
        }
      }
    }
    return moves;
  };
  static const std::vector<Move3> six = make(1), twenty_six = make(3);
  return with_diagonals ? twenty_six : six;
}

}  // namespace volohm::core
