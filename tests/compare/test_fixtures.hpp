#pragma once
// Fixture writers for the compare tests: every input is written into a fresh temp dir
// (support::TempDir).
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "box.hpp"
#include "input_error.hpp"
#include "support/support.hpp"

namespace overmps::compare::testing {

using support::TempDir;
using support::writeFile;

/// The InputError that `f` throws; empty, and a failure of the test, when it throws none.
template <class F>
std::optional<InputError> inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return std::nullopt;
}

struct FixtureParticle {
  Vec3 x;
  int type = 0, free_surface = 0, level = 0;
};

/// A .vtu with point arrays pressure, velocity, type, free_surface, number_density and
/// (if with_level) level, binary appended XML like `overmps run` writes.
void writeVtu(const std::filesystem::path& file, const std::vector<FixtureParticle>& p, bool with_level = true);

/// A horizontal plane z = z0 over [x0, x1] x [y0, y1], n x n quads split into triangles;
/// .vtp (XML) or .vtk (legacy) by the extension.
void writePlane(const std::filesystem::path& file, double z0, double x0, double x1, double y0, double y1, int n);

/// A sphere of radius r about c (vtkSphereSource-like UV sphere), .vtp or .vtk.
void writeSphere(const std::filesystem::path& file, const Vec3& c, double r, int n);

/// A complete MPS run directory: probes.csv (given text), run.json (given text), and when
/// frames is non-empty particles.pvd + vtk/particles_NNNNN.vtu at the given times.
void writeMpsRun(const std::filesystem::path& dir, const std::string& probes_csv, const std::string& run_json,
                 const std::vector<std::pair<double, std::vector<FixtureParticle>>>& frames = {});

}  // namespace overmps::compare::testing
