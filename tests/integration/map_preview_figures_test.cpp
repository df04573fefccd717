// The figures show the model: result.json's map_preview carries the planner's height-field nodes
// with their triangulation and every preview cell's current box, tools/auvplan_plot.py draws them
// (the checks of tests/data/plot/plot_model_checks.py), and `auvplan_plot.py --out DIR` creates DIR.
// Before, the preview had no triangulation and no boxes, the map drew whole cells around each node
// and the centre of each box, and a missing --out directory was an error.
// g++ 12 reports a false -Wrestrict inside inlined std::string concatenation (GCC bug 105329), as
// in cli_end_to_end_test.cpp; only that diagnostic is silenced, for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/synthetic_netcdf.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool have_matplotlib() { return run("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0; }

TEST(MapPreviewFigures, PreviewCarriesTheTriangulatedHeightFieldAndTheCurrentBoxes) {
  auvplan::testing::ScratchDir dir("map_preview");
  const std::string out = dir.file("out");
  ASSERT_EQ(run("'" + std::string(AUVPLAN_CLI_PATH) + "' plan paper-map1 --population 8 --iterations 4 --quiet --no-certify --out '" +
                out + "' >/dev/null 2>&1"),
            0);
  const nlohmann::json result = nlohmann::json::parse(read_text(out + "/result.json"));
  const nlohmann::json& seabed = result.at("map_preview").at("seabed");
  // The built-in seabed is 41 x 41 nodes (docs/scenarios.md): every one of them, as planned.
  ASSERT_EQ(seabed.at("lon_deg").size(), 41u);
  ASSERT_EQ(seabed.at("lon_deg").at(0).size(), 41u);
  EXPECT_EQ(seabed.at("node_step"), nlohmann::json::array({1, 1}));
  EXPECT_EQ(seabed.at("triangulation"), "diagonal_i_j_to_i1_j1");
  const nlohmann::json& arrows = result.at("map_preview").at("currents").at("arrows");
  ASSERT_FALSE(arrows.empty());
  for (const nlohmann::json& a : arrows) {
    const double lo = a.at("speed_mps").at("lo"), hi = a.at("speed_mps").at("hi");
    const double d_lo = a.at("direction_rad").at("lo"), d_hi = a.at("direction_rad").at("hi");
    EXPECT_LE(lo, hi);
    EXPECT_LE(d_lo, d_hi);
    // The nominal vector lies in its box (the stored box is rounded outwards from the built one).
    const double e = a.at("east_mps"), n = a.at("north_mps");
    const double speed = std::hypot(e, n);
    EXPECT_GE(speed, lo - 1e-6);
    EXPECT_LE(speed, hi + 1e-6);
  }
}

TEST(MapPreviewFigures, PlotScriptDrawsTheModelAndCreatesItsOutputDirectory) {
  if (!have_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 with matplotlib absent";
  const std::string script = std::string(AUVPLAN_SOURCE_DIR) + "/tools/auvplan_plot.py";
  EXPECT_EQ(run("/usr/bin/python3 '" + std::string(AUVPLAN_SOURCE_DIR) + "/tests/data/plot/plot_model_checks.py' '" +
                script + "'"),
            0);
  auvplan::testing::ScratchDir dir("map_figures");
  const std::string out = dir.file("out");
  ASSERT_EQ(run("'" + std::string(AUVPLAN_CLI_PATH) + "' plan paper-map1 --population 8 --iterations 4 --quiet --no-certify --out '" +
                out + "' >/dev/null 2>&1"),
            0);
  const std::string figures = dir.file("figures/not/yet/there");
  ASSERT_FALSE(fs::exists(figures));
  EXPECT_EQ(run("/usr/bin/python3 '" + script + "' '" + out + "/result.json' --out '" + figures + "'"), 0);
  for (const char* name : {"map.png", "route_3d.png", "pareto.png"}) {
    EXPECT_TRUE(fs::is_regular_file(figures + "/" + name)) << name;
  }
  // An --out that is a file cannot be created: exit code 5 (cannot write a figure).
  std::ofstream(dir.file("a-file")) << "x";
  EXPECT_EQ(run("/usr/bin/python3 '" + script + "' '" + out + "/result.json' --out '" + dir.file("a-file") +
                "' 2>/dev/null"),
            5);
}

}  // namespace
