// Height maps (solver/height_map.hpp, wall.surface height_map of the wall scenes): the CSV reader
// and its errors, bilinear periodic sampling, the shipped example against the surface its header
// states, a wall built on a map, the period check on a periodic wall, and the map's content in
// the job identity (campaign/job_id.hpp), its path resolved against the study.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>

#include "campaign/job_id.hpp"
#include "campaign/scene_file.hpp"
#include "campaign/study.hpp"
#include "solver/height_map.hpp"
#include "solver/rough_surface.hpp"
#include "solver/scene.hpp"
#include "solver/simulation.hpp"
#include "solver/state.hpp"
#include "tests/support/run_fracsph.hpp"

using namespace fracsph::solver;
namespace fs = std::filesystem;

namespace {
const double kSpacing = std::cbrt(1.0 / 20.0);  // fluid.number_density

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

// Writes datasets (name, rows, cols, values; rows 0 = 1-D) to an HDF5 file, as a user's tool would.
struct Dataset {
  std::string name;
  hsize_t rows, cols;
  std::vector<double> values;
  hid_t file_type = H5T_IEEE_F32LE;
};
std::string write_h5(const fs::path& p, const std::vector<Dataset>& sets) {
  const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  for (const Dataset& d : sets) {
    const hsize_t dims[2] = {d.rows == 0 ? d.cols : d.rows, d.cols};
    const hid_t space = H5Screate_simple(d.rows == 0 ? 1 : 2, dims, nullptr);
    const hid_t ds = H5Dcreate2(f, d.name.c_str(), d.file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data());
    H5Dclose(ds);
    H5Sclose(space);
  }
  H5Fclose(f);
  return p.string();
}

std::string error_of(const std::string& path) {
  try {
    read_height_map(path);
  } catch (const HeightMapError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(HeightMap, ReadsAGridAndNamesTheFileAndLineOfWhatIsWrong) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_map", "read");
  const HeightMap m = read_height_map(write(d / "ok.csv", "# a comment\n1, 2, 3\n\n4,5,6\n"));
  EXPECT_EQ(m.nx, 3);
  EXPECT_EQ(m.ny, 2);
  EXPECT_EQ(m.h, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  const std::string ragged = error_of(write(d / "ragged.csv", "1,2,3\n4,5\n"));
  EXPECT_NE(ragged.find("ragged.csv:2: 2 values, the first row has 3"), std::string::npos) << ragged;
  const std::string nan = error_of(write(d / "nan.csv", "1,2\n3,nan\n"));
  EXPECT_NE(nan.find("nan.csv:2: value 2 'nan' is not a finite number"), std::string::npos) << nan;
  const std::string text = error_of(write(d / "text.csv", "1,2\n3,4 mm\n"));
  EXPECT_NE(text.find("text.csv:2: value 2 '4 mm' is not a finite number"), std::string::npos) << text;
  const std::string small = error_of(write(d / "small.csv", "1,2,3\n"));
  EXPECT_NE(small.find("1 rows of 3 values; a height map needs at least 2 rows of 2"), std::string::npos) << small;
  const std::string missing = error_of((d / "none.csv").string());
  EXPECT_NE(missing.find("none.csv: cannot be read"), std::string::npos) << missing;
  fs::remove_all(d);
}

TEST(HeightMap, ReadsAnHdf5GridAndNamesTheFileAndDatasetOfWhatIsWrong) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_map", "hdf5");
  // Rows along y, as in a CSV file: the same grid either way, whatever the stored number type.
  const std::vector<double> grid = {1, 2, 3, 4, 5, 6};
  const HeightMap csv = read_height_map(write(d / "grid.csv", "1,2,3\n4,5,6\n"));
  const HeightMap h5 = read_height_map(write_h5(d / "grid.h5", {{"z", 2, 3, grid}}));
  EXPECT_EQ(h5.nx, csv.nx);
  EXPECT_EQ(h5.ny, csv.ny);
  EXPECT_EQ(h5.h, csv.h);
  // The signature, not the name, tells the format; integers are read too; among several 2-D
  // datasets the one named height, whatever else the file holds (a 1-D axis here).
  const HeightMap picked = read_height_map(
      write_h5(d / "several.dat",
               {{"x", 0, 3, {0, 1, 2}}, {"other", 2, 2, {9, 9, 9, 9}}, {"height", 2, 3, grid, H5T_STD_I32LE}}));
  EXPECT_EQ(picked.h, grid);
  const std::string unclear =
      error_of(write_h5(d / "unclear.h5", {{"a", 2, 2, {1, 2, 3, 4}}, {"b", 2, 2, {1, 2, 3, 4}}}));
  EXPECT_NE(unclear.find("unclear.h5': holds several 2-D numeric datasets (a, b) and none named 'height'"),
            std::string::npos)
      << unclear;
  const std::string flat = error_of(write_h5(d / "flat.h5", {{"x", 0, 4, {1, 2, 3, 4}}}));
  EXPECT_NE(flat.find("flat.h5': holds no 2-D numeric dataset in its root group"), std::string::npos) << flat;
  const std::string nan = error_of(write_h5(d / "nan.h5", {{"z", 2, 3, {1, 2, 3, 4, NAN, 6}}}));
  EXPECT_NE(nan.find("nan.h5: dataset 'z': row 2, value 2 is not a finite number"), std::string::npos) << nan;
  const std::string small = error_of(write_h5(d / "small.h5", {{"z", 1, 3, {1, 2, 3}}}));
  EXPECT_NE(small.find("small.h5: dataset 'z': 1 rows of 3 values; a height map needs at least 2 rows of 2"),
            std::string::npos)
      << small;
  // A file that starts like HDF5 but is not one: HDF5's own reason, with the file's name.
  const std::string broken = error_of(write(d / "broken.h5", std::string("\x89HDF\r\n\x1a\n") + "not a superblock"));
  EXPECT_NE(broken.find("broken.h5': cannot open file"), std::string::npos) << broken;
  fs::remove_all(d);
}

TEST(HeightMap, SamplesBilinearlyAndPeriodically) {
  HeightMap m;
  m.nx = 2;
  m.ny = 2;
  m.h = {0.0, 1.0, 2.0, 3.0};  // (0,0)=0 (1,0)=1 (0,1)=2 (1,1)=3
  EXPECT_DOUBLE_EQ(height_at(m, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(height_at(m, 1.0, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(height_at(m, 0.5, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(height_at(m, 1.5, 0.0), 0.5);   // between (1,0) and (0,0) across the period
  EXPECT_DOUBLE_EQ(height_at(m, -1.0, 3.0), 3.0);  // (1,1) by periodicity
}

TEST(HeightMap, ShippedExampleIsTheSurfaceItsHeaderStates) {
  const HeightMap m = read_height_map(std::string(FRACSPH_SOURCE_DIR) + "/studies/maps/self-affine-h08.csv");
  SelfAffineSpec spec;
  spec.hurst = 0.8;
  spec.rms = 0.6;
  spec.rolloff = 8.0;
  spec.seed = 3;
  const SelfAffineSurface s(spec, 36, 18, 0.5);
  ASSERT_EQ(m.nx, 36);
  ASSERT_EQ(m.ny, 18);
  for (long j = 0; j < m.ny; ++j)
    for (long i = 0; i < m.nx; ++i)
      ASSERT_NEAR(m.h[static_cast<std::size_t>(j * m.nx + i)], s.at(i, j), 5.1e-7) << i << ", " << j;
}

TEST(HeightMap, AWallsColumnTopsFollowTheMapAndAPeriodThatDoesNotFitIsRefused) {
  // A sine along the slope, 1 h high, over a period of 48 lattice spacings (17.68 h), on an inclined wall
  // of exactly that period: each column's top is the site nearest the map's height there.
  const fs::path d = fracsph::testing::scratch_dir("fracsph_map", "wall");
  const double period = 48.0 * kSpacing;
  std::string csv;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 40; ++i)
      csv += std::to_string(std::sin(2.0 * std::numbers::pi * i / 40.0)) + (i < 39 ? "," : "\n");
  const std::string map = write(d / "sine.csv", csv);
  const std::map<std::string, ParamValue> values = {{"droplet_radius_h", 1.5},
                                                    {"wall.surface", std::string("height_map")},
                                                    {"wall.height_map", map},
                                                    {"wall.height_map_spacing", period / 40.0},
                                                    {"wall.length_h", period - 0.5 * kSpacing}};
  Params prm;
  ASSERT_TRUE(resolve_params(scene_parameters("inclined_wall"), values, prm).empty());
  EXPECT_TRUE(check_scene_params("inclined_wall", prm).empty());
  SimulationState s;
  s.time_step.spacing = kSpacing;
  find_scene("inclined_wall")->build(prm, s);
  std::map<long, double> top;  // by column x
  const Particles& p = s.particles;
  for (std::size_t i = p.n_fluid(); i < p.size(); ++i) {
    const long k = std::lround(2.0 * p.x[i] / kSpacing);
    top[k] = top.count(k) ? std::max(top[k], p.z[i]) : p.z[i];
  }
  ASSERT_EQ(top.size(), 48u);
  double highest = -1e9, lowest = 1e9;
  for (const auto& [k, z] : top) {
    const double u = 0.5 * k * kSpacing / period;  // of the period: the map's origin is the drop's axis
    // The nearest site to the (bilinearly interpolated: ≤ 0.003 off) sine.
    EXPECT_NEAR(z, std::sin(2.0 * std::numbers::pi * u), 0.5 * kSpacing + 0.005)
        << "column at x = " << 0.5 * k * kSpacing;
    highest = std::max(highest, z);
    lowest = std::min(lowest, z);
  }
  EXPECT_NEAR(highest - lowest, 2.0, kSpacing + 1e-9);
  // Another wall period does not hold whole periods of the map: refused, naming the key.
  auto longer = values;
  longer["wall.length_h"] = 1.3 * period;
  Params bad;
  ASSERT_TRUE(resolve_params(scene_parameters("inclined_wall"), longer, bad).empty());
  const auto errors = check_scene_params("inclined_wall", bad);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].key, "wall.height_map");
  EXPECT_NE(errors[0].message.find("must divide the wall's period"), std::string::npos) << errors[0].message;
  // The default period adopts the map's: whole periods from 4 R + 10 h on (R = 2: 18 h, just over
  // one period of 17.68 h, so two), to within half a lattice spacing.
  auto automatic = values;
  automatic.erase("wall.length_h");
  automatic["droplet_radius_h"] = 2.0;
  Params fits;
  ASSERT_TRUE(resolve_params(scene_parameters("inclined_wall"), automatic, fits).empty());
  EXPECT_TRUE(check_scene_params("inclined_wall", fits).empty());
  SimulationState wide;
  wide.time_step.spacing = kSpacing;
  find_scene("inclined_wall")->build(fits, wide);
  EXPECT_NEAR(wide.neighbors.box.length[0], 2.0 * period, 0.5 * kSpacing);
  fs::remove_all(d);
}

TEST(HeightMap, TheMapsContentIsPartOfTheJobAndItsPathIsTheStudys) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_map", "identity");
  fs::create_directories(d / "maps");
  write(d / "maps" / "m.csv", "0,1\n1,0\n");
  std::map<std::string, ParamValue> values = {{"wall.surface", std::string("height_map")},
                                              {"wall.height_map", std::string("maps/m.csv")}};
  fracsph::campaign::resolve_file_paths("sessile_droplet", values, (d / "study.yaml").string());
  EXPECT_EQ(std::get<std::string>(values.at("wall.height_map")), (d / "maps" / "m.csv").string());
  const std::string before = fracsph::campaign::job_id("sessile_droplet", values);
  // The same content elsewhere is the same job (the identity holds the content, not the path).
  auto copy = values;
  copy["wall.height_map"] = write(d / "copy.csv", "0,1\n1,0\n");
  EXPECT_EQ(fracsph::campaign::job_id("sessile_droplet", copy), before);
  write(d / "maps" / "m.csv", "0,2\n1,0\n");
  EXPECT_NE(fracsph::campaign::job_id("sessile_droplet", values), before) << "another map under the same name";
  fs::remove_all(d);
}

TEST(HeightMap, AStudyNamingItsMapRelativelyRunsFromAnywhereAndResumesFromItsCampaign) {
  // The map in the study's base values, the study given by a relative path: the job must read
  // the map beside the study, once resolved (not twice), and the campaign resume from its folder.
  const fs::path d = fracsph::testing::scratch_dir("fracsph_map", "relative");
  fs::create_directories(d / "sub" / "maps");
  write(d / "sub" / "maps" / "m.csv", "0,0.6,0\n0.3,0,-0.6\n");
  write(d / "sub" / "s.yaml",
        "study: mapped\nscene: sessile_droplet\ndroplet_radius_h: 1.2\n"
        "wall: {surface: height_map, height_map: maps/m.csv, height_map_spacing: 1.0}\n"
        "stop: {end_time: 400, max_steps: 2}\ngrid:\n  wall.s_fs: [0.01, 0.03]\n");
  const std::string relative = fs::relative(d / "sub" / "s.yaml", fs::current_path()).string();
  const auto study = fracsph::campaign::load_study(relative);
  ASSERT_EQ(study.jobs.size(), 2u);
  EXPECT_EQ(std::get<std::string>(study.jobs[0].spec.values.at("wall.height_map")),
            (d / "sub" / "maps" / "m.csv").string());
  EXPECT_EQ(fracsph::campaign::load_study((d / "sub" / "s.yaml").string()).jobs[0].id, study.jobs[0].id);
  const auto first = fracsph::testing::run_fracsph("run " + relative + " -j 1 --quiet --dir " + (d / "c").string());
  ASSERT_EQ(first.code, 0) << first.output;
  const auto again = fracsph::testing::run_fracsph("run " + (d / "c").string() + " -j 1 --quiet");
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(again.output.find("changed study"), std::string::npos) << again.output;
  // simulate refuses a bad map with a message, naming the key and file.
  write(d / "sub" / "maps" / "m.csv", "0,1\n2\n");
  write(d / "sub" / "one.yaml",
        "scene: sessile_droplet\nwall: {surface: height_map, height_map: maps/m.csv}\nstop: {end_time: 400}\n");
  const auto bad = fracsph::testing::run_fracsph("simulate " + (d / "sub" / "one.yaml").string() + " --quiet --out " +
                                                 (d / "o").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("m.csv:2: 1 values, the first row has 2"), std::string::npos) << bad.output;
  fs::remove_all(d);
}

TEST(HeightMap, AStudyWithABadMapIsRefusedBeforeAnythingIsWrittenNamingTheFileAndLine) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_map", "study");
  write(d / "bad.csv", "0,1,2\n1,0\n");
  write(d / "s.yaml",
        "study: mapped\nscene: sessile_droplet\nwall: {surface: height_map, height_map: bad.csv}\n"
        "grid:\n  wall.s_fs: [0.01, 0.03]\n");
  const auto r = fracsph::testing::run_fracsph("run " + (d / "s.yaml").string() + " --dir " + (d / "c").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'wall.height_map': " + (d / "bad.csv").string() + ":2: 2 values, the first row has 3"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "c" / "campaign.db"));
  fs::remove_all(d);
}
