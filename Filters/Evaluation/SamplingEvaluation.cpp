#include "SamplingEvaluation.h"

#include "ShortestPaths.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace partaware
{

std::vector<char> BoundaryBand(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const DualGraph& graph, const std::vector<int>& labels, double bandWidth)
{
  if (static_cast<int>(labels.size()) != graph.numberOfFaces)
  {
    throw std::invalid_argument("BoundaryBand: " + std::to_string(labels.size()) +
      " labels for " + std::to_string(graph.numberOfFaces) + " faces");
  }
  std::vector<int> sources;
  std::vector<char> onCut(graph.numberOfFaces, 0);
  for (const auto& e : graph.edges)
  {
    if (labels[e[0]] != labels[e[1]])
    {
      onCut[e[0]] = onCut[e[1]] = 1;
    }
  }
  for (int f = 0; f < graph.numberOfFaces; ++f)
  {
    if (onCut[f])
    {
      sources.push_back(f);
    }
  }
  std::vector<char> band(graph.numberOfFaces, 0);
  if (sources.empty())
  {
    return band;
  }
  const ShortestPaths paths(graph, GeodesicWeights(mesh, geometry, graph));
  const std::vector<double> distance = paths.Distances(sources);
  for (int f = 0; f < graph.numberOfFaces; ++f)
  {
    band[f] = distance[f] <= bandWidth ? 1 : 0;
  }
  return band;
}

BoundaryBandScore ScoreBoundaryBand(const FaceGeometry& geometry, const std::vector<char>& band,
  const std::vector<int>& samples)
{
  BoundaryBandScore score;
  double inside = 0.0, total = 0.0;
  for (size_t f = 0; f < band.size(); ++f)
  {
    total += geometry.areas(static_cast<Eigen::Index>(f));
    inside += band[f] ? geometry.areas(static_cast<Eigen::Index>(f)) : 0.0;
  }
  for (int s : samples)
  {
    score.samplesInBand += band.at(s) ? 1 : 0;
  }
  score.sampleFraction =
    samples.empty() ? 0.0 : static_cast<double>(score.samplesInBand) / samples.size();
  score.areaFraction = total > 0.0 ? inside / total : 0.0;
  score.concentration = score.areaFraction > 0.0 ? score.sampleFraction / score.areaFraction
                                                 : std::numeric_limits<double>::quiet_NaN();
  return score;
}

} // namespace partaware
