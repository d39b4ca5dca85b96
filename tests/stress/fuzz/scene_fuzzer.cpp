// libFuzzer target on the scene loader. The input is a scene's YAML text, optionally followed
// by a NUL byte and --set overrides, one a line. Whatever the input, the loader must either
// return a scene or throw a SceneError whose message starts with the file name; any other
// exception, a crash or a sanitizer report is a finding. A scene that loads is printed
// (sceneToJson), its lattice constants computed and, when small, its particles generated, as a
// run would first do.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "geometry/ParticleGenerator.hpp"
#include "operators/LevelConstants.hpp"
#include "scene/Footprint.hpp"
#include "scene/SceneJson.hpp"
#include "scene/SceneLoader.hpp"

using namespace overmps;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const auto nul = in.find('\0');
  const std::string yaml = in.substr(0, nul);
  std::vector<std::string> sets;
  if (nul != std::string::npos) {
    std::string rest = in.substr(nul + 1);
    for (std::size_t at = 0; at <= rest.size() && sets.size() < 8;) {
      const auto nl = std::min(rest.find('\n', at), rest.size());
      sets.push_back(rest.substr(at, nl - at));
      at = nl + 1;
    }
  }
  try {
    const Scene s = loadSceneFromString(yaml, "fuzz.yaml", sets);
    (void)sceneToJson(s).dump();
    const auto& n = s.numerics;
    (void)LevelConstants::make(s.spacing, n.re_number_density, n.re_laplacian);
    if (s.overlap) (void)estimateFootprint(s, s.overlap->spacing, s.overlap->region);
    if (estimateFootprint(s, s.spacing, std::nullopt).lattice_points < 2e4)
      (void)generateParticles({s.tank, s.open_top, s.obstacles, s.fluid, s.spacing, n.wall_layers, {}});
  } catch (const SceneError& e) {
    if (std::string(e.what()).rfind("fuzz.yaml", 0) != 0) {
      std::fprintf(stderr, "SceneError without the file name: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
