// PartAware core: shortest-path distances on a weighted dual graph (Boost.Graph Dijkstra). VTK-free.
#pragma once

#include "DualGraph.h"

#include <limits>
#include <memory>
#include <vector>

namespace partaware
{

/// Distances of faces that cannot be reached from any source.
constexpr double kUnreachable = std::numeric_limits<double>::infinity();

/// Shortest paths over a DualGraph with one non-negative weight per dual edge.
///
/// The Boost.Graph CSR graph is built once in the constructor; Distances() is const and
/// thread-safe, so many queries can run in parallel (e.g. one per landmark in an OpenMP loop).
class ShortestPaths
{
public:
  /// @pre weights.size() == graph.NumberOfEdges(), every weight finite and >= 0
  ///      (std::invalid_argument otherwise).
  ShortestPaths(const DualGraph& graph, const Eigen::VectorXd& weights);
  ~ShortestPaths();
  ShortestPaths(const ShortestPaths&) = delete;
  ShortestPaths& operator=(const ShortestPaths&) = delete;

  int NumberOfNodes() const;

  /// Distance of every face to the nearest of `sources` (multi-source Dijkstra); faces in other
  /// connected components get kUnreachable. When nearestSource is given it receives, per face,
  /// the index into `sources` of the source it is nearest to (-1 when unreachable); ties go to
  /// the source found first by Dijkstra, which is deterministic.
  /// @pre sources non-empty, each in [0, NumberOfNodes()) (std::out_of_range otherwise).
  std::vector<double> Distances(
    const std::vector<int>& sources, std::vector<int>* nearestSource = nullptr) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace partaware
