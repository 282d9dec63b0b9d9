// End-to-end: `volohm map` on every supported format, and its messages on bad
// input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/apps/volohm_process.h"

namespace {

using ::testing::HasSubstr;

using volohm::testing::CommandRun;
using volohm::testing::Volohm;

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("volohm_map_e2e_" + std::to_string(getpid()) + "_" + name))
      .string();
}

const std::string kData = VOLOHM_SHARED_DATA;

TEST(VolohmMapCli, InfoOnEveryFormat) {
  const CommandRun geb = Volohm("map info " + kData + "/octomap/geb079.bt");
  ASSERT_EQ(geb.exit_code, 0) << geb.output;
  EXPECT_THAT(geb.output, HasSubstr("532566 nodes"));
  EXPECT_THAT(geb.output, HasSubstr("143729 occupied leaves"));
  EXPECT_THAT(geb.output, HasSubstr("resolution  0.08 m"));
  EXPECT_THAT(geb.output, HasSubstr("octree      OcTree, 532566 nodes"));
  // Every occupancy type writes the OcTree's .bt stream: geb079 under
  // ColorOcTree's id is a ColorOcTree file.
  std::string text;
  {
    std::ifstream in(kData + "/octomap/geb079.bt", std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t id_at = text.find("id OcTree\n");
  ASSERT_NE(id_at, std::string::npos);
  const std::string color = Temp("color.bt");
  std::ofstream(color, std::ios::binary)
      << text.substr(0, id_at) << "id ColorOcTree\n"
      << text.substr(id_at + 10);
  const CommandRun colored = Volohm("map info " + color);
  ASSERT_EQ(colored.exit_code, 0) << colored.output;
  EXPECT_THAT(colored.output,
              HasSubstr("octree      ColorOcTree (read as occupancy), 532566 "
                        "nodes, "));
  EXPECT_THAT(colored.output, HasSubstr("143729 occupied leaves"));
  std::filesystem::remove(color);
  const CommandRun maze =
      Volohm("map info " + kData + "/movingai/maze/maze512-1-0.map");
  ASSERT_EQ(maze.exit_code, 0) << maze.output;
  EXPECT_THAT(maze.output, HasSubstr("512 x 512 cells"));
  const CommandRun lake = Volohm("map info 8x8");
  EXPECT_THAT(lake.output, HasSubstr("occupied    10"));
}

TEST(VolohmMapCli, RenderAndConvert) {
  const std::string png = Temp("geb.png");
  ASSERT_EQ(Volohm("map render " + kData + "/octomap/geb079.bt --out " + png)
                .exit_code,
            0);
  EXPECT_TRUE(std::filesystem::exists(png));
  const std::string tree = Temp("arena.bt"), slice = Temp("arena.map");
  const CommandRun to_tree =
      Volohm("map convert " + kData + "/movingai/dao/arena.map " + tree +
             " --resolution 0.5");
  ASSERT_EQ(to_tree.exit_code, 0) << to_tree.output;
  const CommandRun to_slice = Volohm("map convert " + tree + " " + slice);
  ASSERT_EQ(to_slice.exit_code, 0) << to_slice.output;
  EXPECT_THAT(Volohm("map info " + slice).output, HasSubstr("98 x 98 cells"));
  for (const std::string view : {"side", "front"}) {
    const std::string side = Temp(view + ".png");
    const CommandRun run =
        Volohm("map render " + kData + "/octomap/geb079.bt --view " + view +
               " --slab -1 0 --out " + side);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_GT(std::filesystem::file_size(side), 100u) << view;
  }
}

TEST(VolohmMapCli, BadInputExitsTwoNamingTheFile) {
  const std::string bad = Temp("bad.bt");
  std::ofstream(bad) << "not an octree\n";
  CommandRun run = Volohm("map info " + bad);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output,
              HasSubstr(bad + ":1: 'not an octree' is not an OctoMap header"));
  const std::string ragged = Temp("ragged.map");
  std::ofstream(ragged) << "type octile\nheight 2\nwidth 3\nmap\n...\n..\n";
  run = Volohm("map info " + ragged);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output,
              HasSubstr(ragged + ":6: row has 2 cells; expected width 3"));
  run = Volohm("map convert 4x4 " + Temp("x.map"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("cannot convert 4x4"));
  run = Volohm("map render 4x4");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("--out"));
  run = Volohm("map render 4x4 --view side --out " + Temp("x.png"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("4x4: --view side needs an octree"));
  run = Volohm("map render " + kData + "/octomap/geb079.bt --view side " +
               "--slab 3 1 --out " + Temp("x.png"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("slab [3, 1] is invalid"));
  run = Volohm("map render " + kData + "/octomap/geb079.bt --view side " +
               "--slab 50 60 --out " + Temp("x.png"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("slab [50, 60] misses the octree's y "
                                    "range [-7.52, 7.44] m"));
  run = Volohm("map render " + kData + "/octomap/geb079.bt --slab 0 1 " +
               "--out " + Temp("x.png"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("--slab is for the side and front views"));
}

TEST(VolohmCli, AMistypedCommandIsAnsweredWithTheClosestOne) {
  CommandRun run = Volohm("replicat --trials 2");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output,
            "volohm: unknown command 'replicat'; did you mean 'replicate'? "
            "(see --help)\n");
  run = Volohm("xyzzy");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output, "volohm: unknown command 'xyzzy' (see --help)\n");
  run = Volohm("map inf 4x4");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("unknown command 'inf'; did you mean "
                                    "'info'?"));
}

}  // namespace
