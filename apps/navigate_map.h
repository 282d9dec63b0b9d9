// navigate's map.png: one panel per controller, north up as `volohm map
// render` draws maps, in world metres with a scale bar. Each panel shows the
// ground truth after the change, the controller's belief at the end over it,
// the changed cells, the route it planned or had learnt before the change,
// and the path it drove from the change until it reached the goal. The
// rasters go to map_data/ beside the gnuplot script (map.gp), which draws
// the axes, titles and legend over them.
#pragma once

#include <string>

#include "navigation/run_navigation.h"

namespace volohm::apps {

// Writes map.gp and map_data/ into `dir`, and map.png when gnuplot renders
// it; returns whether it did.
bool WriteNavigateMap(const std::string& dir,
                      const navigation::NavResult& result);

}  // namespace volohm::apps
