#include "ShortestPaths.h"

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/dijkstra_shortest_paths_no_color_map.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace partaware
{

// 32-bit vertex and edge indices: half the memory traffic of the default size_t ones, and a
// dual graph of more than 2^31 arcs would not fit the rest of the pipeline anyway.
using CsrGraph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, double,
  boost::no_property, std::uint32_t, std::uint32_t>;

struct ShortestPaths::Internals
{
  CsrGraph graph;
};

ShortestPaths::ShortestPaths(const DualGraph& graph, const Eigen::VectorXd& weights)
  : Impl(new Internals)
{
  if (weights.size() != graph.NumberOfEdges())
  {
    throw std::invalid_argument("ShortestPaths: " + std::to_string(weights.size()) +
      " weights for " + std::to_string(graph.NumberOfEdges()) + " dual edges");
  }
  std::vector<std::pair<int, int>> arcs;
  std::vector<double> arcWeights;
  arcs.reserve(2 * graph.edges.size());
  arcWeights.reserve(2 * graph.edges.size());
  for (int e = 0; e < graph.NumberOfEdges(); ++e)
  {
    const double w = weights(e);
    if (!(w >= 0.0) || !std::isfinite(w))
    {
      throw std::invalid_argument("ShortestPaths: weight of dual edge " + std::to_string(e) +
        " is " + std::to_string(w) + "; weights must be finite and >= 0");
    }
    arcs.emplace_back(graph.edges[e][0], graph.edges[e][1]);
    arcWeights.push_back(w);
    arcs.emplace_back(graph.edges[e][1], graph.edges[e][0]);
    arcWeights.push_back(w);
  }
  Impl->graph = CsrGraph(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(),
    arcWeights.begin(), static_cast<size_t>(graph.numberOfFaces));
}

ShortestPaths::~ShortestPaths() = default;

int ShortestPaths::NumberOfNodes() const
{
  return static_cast<int>(boost::num_vertices(Impl->graph));
}

std::vector<double> ShortestPaths::Distances(
  const std::vector<int>& sources, std::vector<int>* nearestSource) const
{
  const int n = NumberOfNodes();
  if (sources.empty())
  {
    throw std::out_of_range("ShortestPaths: no source face given");
  }
  for (int s : sources)
  {
    if (s < 0 || s >= n)
    {
      throw std::out_of_range("ShortestPaths: source face " + std::to_string(s) +
        " is outside [0, " + std::to_string(n) + ")");
    }
  }
  const CsrGraph& g = Impl->graph;
  std::vector<double> distance(n, kUnreachable);
  std::vector<CsrGraph::vertex_descriptor> predecessor(nearestSource ? n : 0);
  auto index = boost::get(boost::vertex_index, g);
  auto distanceMap = boost::make_iterator_property_map(distance.begin(), index);
  const auto weightMap = boost::get(boost::edge_bundle, g);
  const auto run = [&](auto predecessorMap) {
    if (sources.size() == 1)
    {
      // One source (the landmark and per-face queries): Boost's variant without a colour map,
      // which tells unvisited faces by their infinite distance and needs no colour array.
      const auto s = static_cast<CsrGraph::vertex_descriptor>(sources.front());
      boost::put(predecessorMap, s, s);
      distance[s] = 0.0;
      boost::dijkstra_shortest_paths_no_color_map_no_init(g, s, predecessorMap, distanceMap,
        weightMap, index, std::less<double>(), boost::closed_plus<double>(kUnreachable),
        kUnreachable, 0.0, boost::dijkstra_visitor<boost::null_visitor>());
    }
    else
    {
      boost::dijkstra_shortest_paths(g, sources.begin(), sources.end(), predecessorMap,
        distanceMap, weightMap, index, std::less<double>(),
        boost::closed_plus<double>(kUnreachable), kUnreachable, 0.0,
        boost::dijkstra_visitor<boost::null_visitor>());
    }
  };
  if (nearestSource)
  {
    run(boost::make_iterator_property_map(predecessor.begin(), index));
  }
  else
  {
    run(boost::dummy_property_map()); // no predecessor writes when no one reads them
  }

  if (nearestSource)
  {
    // Follow predecessors to the root of each shortest-path tree; the root is a source.
    std::vector<int>& label = *nearestSource;
    label.assign(n, -2); // -2: not resolved yet
    for (size_t k = 0; k < sources.size(); ++k)
    {
      if (label[sources[k]] == -2)
      {
        label[sources[k]] = static_cast<int>(k); // first occurrence of a repeated source wins
      }
    }
    std::vector<int> path;
    for (int v = 0; v < n; ++v)
    {
      if (label[v] != -2)
      {
        continue;
      }
      if (distance[v] == kUnreachable)
      {
        label[v] = -1;
        continue;
      }
      int u = v;
      while (label[u] == -2)
      {
        path.push_back(u);
        u = static_cast<int>(predecessor[u]);
      }
      for (int p : path)
      {
        label[p] = label[u];
      }
      path.clear();
    }
  }
  return distance;
}

} // namespace partaware
