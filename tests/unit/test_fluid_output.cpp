// Output and restart layout of the fluid grid (core/fluid/vtk_writer.h, core/fluid/restart_layout.h):
//  - the VTK file of a 2 x 1 x 3 grid has the legacy STRUCTURED_POINTS header (n+1 points, origin, spacing),
//    the scalars in order with one value per cell and the vector field, as the VTK file format specifies;
//  - the running mean of three samples is their mean and starts again on reset;
//  - a restart header round-trips (version 3 with its definition, version 2 without), and a changed
//    definition is named with both values.
#include "fluid/restart_layout.h"
#include "fluid/vtk_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace fluidbed::fluid;

TEST(VtkWriter, LegacyStructuredPointsFile)
{
  const Grid g({2, 1, 3}, {0.0, -1.0, 0.5}, {0.2, 1.0, 2.0}, {false, false, false});
  const std::vector<double> a{1, 2, 3, 4, 5, 6}, b{-1, -2, -3, -4, -5, -6}, z(6, 0.0), vz{0.5, 0, 0, 0, 0, 7};
  const std::string path = ::testing::TempDir() + "fluidbed_vtk_test.vtk";
  ASSERT_TRUE(write_vtk(path, g, "title line", {{"alpha", a.data()}, {"beta", b.data()}}, "velocity", z.data(),
                        z.data(), vz.data()));
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::remove(path.c_str());
  ASSERT_EQ(lines.size(), 8u + 2 * (2 + 6) + 1 + 6);  // header, two scalars, vectors
  EXPECT_EQ(lines[0], "# vtk DataFile Version 3.0");
  EXPECT_EQ(lines[1], "title line");
  EXPECT_EQ(lines[2], "ASCII");
  EXPECT_EQ(lines[3], "DATASET STRUCTURED_POINTS");
  EXPECT_EQ(lines[4], "DIMENSIONS 3 2 4");
  EXPECT_EQ(lines[5], "ORIGIN 0 -1 0.5");
  EXPECT_EQ(lines[6], "SPACING 0.1 2 0.5");
  EXPECT_EQ(lines[7], "CELL_DATA 6");
  EXPECT_EQ(lines[8], "SCALARS alpha double 1");
  EXPECT_EQ(lines[9], "LOOKUP_TABLE default");
  EXPECT_EQ(lines[10], "1");
  EXPECT_EQ(lines[15], "6");
  EXPECT_EQ(lines[16], "SCALARS beta double 1");
  EXPECT_EQ(lines[18], "-1");
  EXPECT_EQ(lines[24], "VECTORS velocity double");
  EXPECT_EQ(lines[25], "0 0 0.5");
  EXPECT_EQ(lines[30], "0 0 7");
}

TEST(VtkWriter, UnwritablePathIsReported)
{
  const Grid g({1, 1, 1}, {0, 0, 0}, {1, 1, 1}, {false, false, false});
  const double one = 1.0;
  EXPECT_FALSE(write_vtk("/nonexistent-dir/x.vtk", g, "t", {{"a", &one}}, "v", nullptr, nullptr, nullptr));
}

TEST(VtkWriter, RunningMean)
{
  RunningMean m;
  const double s1[2] = {1, 10}, s2[2] = {2, 20}, s3[2] = {6, 0};
  m.add(s1, 2);
  m.add(s2, 2);
  m.add(s3, 2);
  EXPECT_EQ(m.samples(), 3u);
  EXPECT_DOUBLE_EQ(m.mean()[0], 3.0);
  EXPECT_DOUBLE_EQ(m.mean()[1], 10.0);
  m.reset();
  m.add(s2, 2);
  EXPECT_DOUBLE_EQ(m.mean()[1], 20.0);
  const double s4[3] = {3, 3, 3};
  m.add(s4, 3);  // another size: a new mean
  EXPECT_EQ(m.samples(), 1u);
  EXPECT_DOUBLE_EQ(m.mean()[2], 3.0);
}

TEST(RestartLayout, HeaderRoundTripsWithItsDefinition)
{
  const Grid g({4, 2, 8}, {0, 0, 0}, {0.04, 0.02, 0.16}, {true, false, false});
  MappingParams m;
  m.kind = Mapping::Kernel;
  m.sigma = 0.005;
  FluidParams p;
  p.rho = 1000.0;
  KEpsilonParams k;
  const auto def = fluid_definition(g, m, p, false, k);
  ASSERT_EQ(def.size(), 17u);
  EXPECT_EQ(def[5].first, "bounds z hi");
  EXPECT_DOUBLE_EQ(def[5].second, 0.16);
  EXPECT_EQ(def[6].second, 1.0);  // periodic x
  EXPECT_EQ(def[10].second, 0.005);  // kernel width
  RestartHeader h;
  h.n = g.n;
  h.turbulence = false;
  h.have_old_flux = true;
  h.last_solve_step = 1234;
  h.u0 = 0.07;
  h.nfields = 13;
  for (const auto &kv : def) h.definition.push_back(kv.second);
  std::vector<double> buf = encode_restart_header(h);
  ASSERT_EQ(buf.size(), std::size_t(kRestartHeader) + 1 + def.size());
  EXPECT_EQ(buf[0], double(kRestartVersion));
  EXPECT_EQ(buf[kRestartHeader], double(def.size()));
  buf.push_back(42.0);  // the first state value
  RestartHeader r;
  const std::size_t pos = decode_restart_header(buf.data(), r);
  EXPECT_EQ(buf[pos], 42.0);
  EXPECT_EQ(r.n, h.n);
  EXPECT_TRUE(r.have_old_flux);
  EXPECT_EQ(r.last_solve_step, 1234.0);
  EXPECT_EQ(r.u0, 0.07);
  EXPECT_EQ(r.nfields, 13);
  EXPECT_EQ(definition_differences(r.definition, def), "");

  p.rho = 1.2;
  const std::string diff = definition_differences(r.definition, fluid_definition(g, m, p, false, k));
  EXPECT_EQ(diff, "density 1000 (restart) vs 1.2 (this fix)");
  EXPECT_NE(definition_differences({1.0}, def).find("definition length"), std::string::npos);
}

TEST(RestartLayout, VersionTwoHasNoDefinition)
{
  const std::vector<double> v2 = {2, 3, 4, 5, 1, 0, 10, 0.5, 17, 99.0};
  RestartHeader r;
  EXPECT_EQ(decode_restart_header(v2.data(), r), std::size_t(kRestartHeader));
  EXPECT_EQ(r.version, 2);
  EXPECT_TRUE(r.turbulence);
  EXPECT_TRUE(r.definition.empty());
  const std::vector<double> v9 = {9, 0, 0, 0, 0, 0, 0, 0, 0};
  decode_restart_header(v9.data(), r);
  EXPECT_EQ(r.version, 9);  // unknown: only the version is read
}
