// The Princeton Segmentation Benchmark subset in ../shared/psb as the benchmarks read it: the
// category of a model id, the benchmark's k per model, the models present, the sets of positions
// the split-half protocol chooses on and scores on, the human segmentations of a model and the
// humans' leave-one-out score.
#pragma once

#include "SegIO.h"
#include "SegmentationEvaluation.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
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

/// Position of a model inside its benchmark category, 1-20 (category c holds ids 20c+1..20c+20;
/// positions, not ranks among the meshes present: Fish and Bird lack position 7 and 11).
inline int PsbPosition(int model)
{
  return (model - 1) % 20 + 1;
}

/// A set of positions [first, last] of every category.
struct PsbPositionSet
{
  std::string name;
  int first = 1, last = 20;
  bool Contains(int model) const
  {
    const int p = PsbPosition(model);
    return p >= first && p <= last;
  }
};

/// The sets every split-half report scores: the two halves of the twelve positions of each
/// category, and the four positions the project had before 2026-12-23 against the eight added.
inline const std::vector<PsbPositionSet>& PsbSplitSets()
{
  static const std::vector<PsbPositionSet> sets = { { "positions 1-6", 1, 6 },
    { "positions 7-12", 7, 12 }, { "positions 1-4", 1, 4 }, { "positions 5-12", 5, 12 } };
  return sets;
}

/// The split-half directions as indices into PsbSplitSets(): choose on .first, score on
/// .second (1-6 -> 7-12, 7-12 -> 1-6, 1-4 -> 5-12, 5-12 -> 1-4).
inline const std::vector<std::pair<int, int>>& PsbSplitDirections()
{
  static const std::vector<std::pair<int, int>> directions = { { 0, 1 }, { 1, 0 }, { 2, 3 },
    { 3, 2 } };
  return directions;
}

/// The humans' leave-one-out score of one model: every human segmentation scored as a candidate
/// against all the others (EvaluateAgainstReferences, not split into connected pieces: the
/// benchmark's groupSegEval reads the humans as they are), averaged over the humans. NaN RI when
/// the model has fewer than two.
inline SegmentationScores HumansLeaveOneOut(
  const TriangleMesh& mesh, const std::vector<std::vector<int>>& references)
{
  if (references.size() < 2)
  {
    SegmentationScores none;
    none.randIndexError = std::numeric_limits<double>::quiet_NaN();
    return none;
  }
  SegmentationEvaluationParameters p;
  p.splitCandidate = false;
  std::vector<SegmentationScores> each;
  for (size_t h = 0; h < references.size(); ++h)
  {
    std::vector<std::vector<int>> others;
    for (size_t o = 0; o < references.size(); ++o)
      if (o != h)
        others.push_back(references[o]);
    each.push_back(EvaluateAgainstReferences(mesh, references[h], others, p));
  }
  return AverageScores(each);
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

/// The human segmentations seg/N/*.seg of model N (in the folder's order), one label per face
/// of its mesh of `faces` faces.
inline std::vector<std::vector<int>> ReadHumanSegmentations(
  const std::string& psb, int model, int faces)
{
  std::vector<std::vector<int>> references;
  for (const auto& e : std::filesystem::directory_iterator(psb + "/seg/" + std::to_string(model)))
  {
    if (e.path().extension() == ".seg")
    {
      references.push_back(ReadSegFile(e.path().string(), faces));
    }
  }
  return references;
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
