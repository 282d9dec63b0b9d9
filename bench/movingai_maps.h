// The shared Moving AI maps the planning benchmarks run on, with their
// scenario files (../shared/data/movingai).
#pragma once

namespace volohm::bench {

inline constexpr const char* kMovingAiMaps[][2] = {
    {"dao/arena.map", "dao/arena.map.scen"},
    {"maze/maze512-1-0.map", "maze/maze512-1-0.map.scen"},
    {"random/random512-10-0.map", "random/random512-10-0.map.scen"},
    {"room/8room_000.map", "room/8room_000.map.scen"},
    {"street/Berlin_0_512.map", "street/Berlin_0_512.map.scen"},
};

}  // namespace volohm::bench
