// The Princeton Segmentation Benchmark subset in ../shared/psb as the benchmarks read it: the
// category of a model id, the benchmark's k per model, the models present.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace partaware
{
namespace bench
{

/// Category names by (model id - 1) / 20 (ids 261-280 belong to no benchmark category).
inline const char* PsbCategory(int model)
{
  static const char* names[] = { "Human", "Cup", "Glasses", "Airplane", "Ant", "Chair",
    "Octopus", "Table", "Teddy", "Hand", "Plier", "Fish", "Bird", "(none)", "Armadillo", "Bust",
    "Mech", "Bearing", "Vase", "FourLeg" };
  return names[(model - 1) / 20];
}

/// nseg-by-model.txt: entry N - 1 is the k the benchmark hands a method for model N.
inline std::vector<int> ReadBenchmarkParts(const std::string& psb)
{
  std::vector<int> nseg;
  std::ifstream in(psb + "/nseg-by-model.txt");
  int k;
  while (in >> k)
  {
    nseg.push_back(k);
  }
  return nseg;
}

/// Ids of the meshes off/N.off present, ascending.
inline std::vector<int> ListModels(const std::string& psb)
{
  std::vector<int> models;
  for (const auto& e : std::filesystem::directory_iterator(psb + "/off"))
  {
    if (e.path().extension() == ".off")
    {
      models.push_back(std::stoi(e.path().stem().string()));
    }
  }
  std::sort(models.begin(), models.end());
  return models;
}

} // namespace bench
} // namespace partaware
