#include "PartAwareMetric.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace partaware
{

std::string MetricWeights::Validate() const
{
  const double w[4] = { geodesic, angular, vsi, sdf };
  const char* names[4] = { "alpha (geodesic)", "beta (angular)", "gamma (VSI)", "delta (SDF)" };
  for (int k = 0; k < 4; ++k)
  {
    if (!std::isfinite(w[k]) || w[k] < 0.0 || w[k] > 1.0)
    {
      std::ostringstream msg;
      msg << names[k] << " = " << w[k] << " is outside [0, 1]";
      return msg.str();
    }
  }
  const double sum = geodesic + angular + vsi + sdf;
  if (std::abs(sum - 1.0) > 1e-6)
  {
    std::ostringstream msg;
    msg << "the metric weights must sum to 1 (alpha + beta + gamma + delta = " << sum << ")";
    return msg.str();
  }
  return std::string();
}

MetricWeights MetricWeights::Preset(const std::string& name)
{
  auto make = [](double a, double b, double c, double d) {
    MetricWeights w;
    w.geodesic = a;
    w.angular = b;
    w.vsi = c;
    w.sdf = d;
    return w;
  };
  if (name == "segmentation" || name == "part-aware")
    return make(0.01, 0.195, 0.795, 0);
  if (name == "registration")
    return make(0.1, 0, 0.9, 0);
  if (name == "sampling")
    return make(0.01, 0, 0.99, 0);
  if (name == "retrieval")
    return make(0.02, 0, 0.98, 0);
  if (name == "geodesic")
    return make(1, 0, 0, 0);
  if (name == "geodesic-angular")
    return make(0.2, 0.8, 0, 0);
  if (name == "sdf")
    return make(0, 0, 0, 1);
  throw std::invalid_argument("unknown metric preset '" + name +
    "' (known: segmentation, part-aware, registration, sampling, retrieval, geodesic, "
    "geodesic-angular, sdf)");
}

EdgeWeightSet SurfaceEdgeWeights(
  const TriangleMesh& mesh, const FaceGeometry& geometry, const DualGraph& graph)
{
  EdgeWeightSet set;
  set.geodesic = NormalizeWeights(GeodesicWeights(mesh, geometry, graph));
  set.angular = NormalizeWeights(AngularWeights(geometry, graph));
  return set;
}

Eigen::VectorXd BlendEdgeWeights(const EdgeWeightSet& set, const MetricWeights& weights)
{
  const std::string invalid = weights.Validate();
  if (!invalid.empty())
  {
    throw std::invalid_argument(invalid);
  }
  const Eigen::Index n = set.geodesic.size();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  auto add = [&](const Eigen::VectorXd& w, double factor, const char* what) {
    if (factor == 0.0)
    {
      return;
    }
    if (w.size() != n)
    {
      throw std::invalid_argument(std::string("the metric gives weight to the ") + what +
        " graph, but its edge weights were not computed (" + std::to_string(w.size()) +
        " weights for " + std::to_string(n) + " edges)");
    }
    out += factor * w;
  };
  add(set.geodesic, weights.geodesic, "geodesic");
  add(set.angular, weights.angular, "angular");
  add(set.vsi, weights.vsi, "VSI");
  add(set.sdf, weights.sdf, "SDF");
  return out;
}

} // namespace partaware
