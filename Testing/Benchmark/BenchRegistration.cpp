// Spectral registration (paper §5.2) on PSB humans with known correspondences: geodesic-only
// against geodesic + VSI. For each model three test pairs (source = original mesh unless said):
//   stretch  one limb stretched along its axis beyond a cut plane (factor 1.5); same
//            connectivity, so the truth is the identity;
//   pose     the same limb rotated by 60 degrees about its joint, blended smoothly over the
//            first 30 % of the limb; truth the identity;
//   remesh   source = a midpoint-subdivided copy (4x the faces), target = the original; truth:
//            an original vertex is itself, an edge-midpoint vertex the lower-index endpoint of its
//            edge (both endpoints are equally near).
// Two limbs per model, each stretched and posed on its own: the first limb's tip is the vertex
// farthest (along mesh edges) from the vertex nearest the centroid, the second's the vertex
// farthest from both; the limb is the vertices within 0.18 of the geodesic diameter of the tip;
// its joint is the mean of the vertices at 0.16-0.18 from the tip, its axis the unit vector
// joint -> tip.
// Error of a source vertex: the geodesic distance (Dijkstra along the target's mesh edges)
// between the target vertex found and the true one, divided by the target's geodesic diameter
// (double-sweep estimate); mean and 90th percentile over every 20th source vertex. Times: the
// registration from the two face VSI sets (vertex metric, embeddings, ICP; the ray casting of
// the VSIs is not included), and the part of it spent before the ICP.
//
//   BenchRegistration PSB_DIR [--models 1,2,3,4] [--threads N] [--landmarks S] [--dimension K]
//                     [--sigma X]
#include "OffIO.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "ShortestPaths.h"
#include "SpectralRegistration.h"
#include "VertexGraph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace partaware;

namespace
{

constexpr double kPi = 3.14159265358979323846;

struct Geodesics
{
  DualGraph graph;
  Eigen::VectorXd lengths;
  std::unique_ptr<ShortestPaths> paths;
  double diameter = 0.0;

  explicit Geodesics(const TriangleMesh& mesh)
    : graph(BuildVertexGraph(mesh))
    , lengths(EdgeLengthWeights(mesh, graph))
    , paths(new ShortestPaths(graph, lengths))
  {
    const std::vector<double> d0 = paths->Distances({ 0 });
    const int far = static_cast<int>(std::max_element(d0.begin(), d0.end()) - d0.begin());
    const std::vector<double> d1 = paths->Distances({ far });
    diameter = *std::max_element(d1.begin(), d1.end());
  }
};

struct Limb
{
  std::vector<char> inside;
  Eigen::Vector3d joint, axis;
};

/// Limb `which` (0 or 1) of the mesh: limb 0's tip is the vertex farthest (along mesh edges)
/// from the vertex nearest the centroid, limb 1's the vertex farthest from both of those.
Limb FindLimb(const TriangleMesh& mesh, const Geodesics& g, int which)
{
  const Eigen::RowVector3d centre = mesh.vertices.colwise().mean();
  int middle = 0;
  (mesh.vertices.rowwise() - centre).rowwise().squaredNorm().minCoeff(&middle);
  const auto farthest = [](const std::vector<double>& d) {
    return static_cast<int>(std::max_element(d.begin(), d.end()) - d.begin());
  };
  const std::vector<double> fromMiddle = g.paths->Distances({ middle });
  int tip = farthest(fromMiddle);
  if (which == 1)
    tip = farthest(g.paths->Distances({ middle, tip }));
  const std::vector<double> fromTip = g.paths->Distances({ tip });
  Limb limb;
  limb.inside.assign(mesh.NumberOfVertices(), 0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int ring = 0;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const double t = fromTip[v] / g.diameter;
    limb.inside[v] = t < 0.18;
    if (t >= 0.16 && t < 0.18)
    {
      sum += mesh.vertices.row(v).transpose();
      ++ring;
    }
  }
  limb.joint = sum / std::max(1, ring);
  limb.axis = (mesh.vertices.row(tip).transpose() - limb.joint).normalized();
  return limb;
}

TriangleMesh Stretch(const TriangleMesh& mesh, const Limb& limb, double factor)
{
  TriangleMesh out = mesh;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const Eigen::Vector3d x = mesh.vertices.row(v).transpose();
    const double s = (x - limb.joint).dot(limb.axis);
    if (limb.inside[v] && s > 0)
      out.vertices.row(v) = (x + (factor - 1.0) * s * limb.axis).transpose();
  }
  return out;
}

TriangleMesh Bend(const TriangleMesh& mesh, const Limb& limb, double degrees)
{
  // rotation axis: perpendicular to the limb axis and to the coordinate axis least aligned
  Eigen::Index least = 0;
  limb.axis.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d hinge = limb.axis.cross(Eigen::Vector3d::Unit(least)).normalized();
  double length = 0.0;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    if (limb.inside[v])
      length = std::max(length, (mesh.vertices.row(v).transpose() - limb.joint).dot(limb.axis));
  TriangleMesh out = mesh;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const Eigen::Vector3d x = mesh.vertices.row(v).transpose();
    const double s = (x - limb.joint).dot(limb.axis);
    if (!limb.inside[v] || s <= 0)
      continue;
    const double t = std::min(1.0, s / (0.3 * length));
    const double blend = t * t * (3 - 2 * t); // smoothstep
    const Eigen::Matrix3d r =
      Eigen::AngleAxisd(blend * degrees * kPi / 180.0, hinge).toRotationMatrix();
    out.vertices.row(v) = (limb.joint + r * (x - limb.joint)).transpose();
  }
  return out;
}

/// Midpoint subdivision; truth[v] = the original vertex of v (lower endpoint for midpoints).
TriangleMesh Subdivide(const TriangleMesh& mesh, std::vector<int>& truth)
{
  const DualGraph edges = BuildVertexGraph(mesh);
  const int nv = mesh.NumberOfVertices();
  std::map<std::pair<int, int>, int> midpoint;
  TriangleMesh out;
  out.vertices.resize(nv + edges.NumberOfEdges(), 3);
  out.vertices.topRows(nv) = mesh.vertices;
  truth.resize(nv + edges.NumberOfEdges());
  for (int v = 0; v < nv; ++v)
    truth[v] = v;
  for (int e = 0; e < edges.NumberOfEdges(); ++e)
  {
    const int a = edges.edges[e][0], b = edges.edges[e][1];
    out.vertices.row(nv + e) = 0.5 * (mesh.vertices.row(a) + mesh.vertices.row(b));
    midpoint[{ a, b }] = nv + e;
    truth[nv + e] = a;
  }
  const auto mid = [&](int a, int b) { return midpoint.at({ std::min(a, b), std::max(a, b) }); };
  out.faces.resize(4 * mesh.NumberOfFaces(), 3);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int a = mesh.faces(f, 0), b = mesh.faces(f, 1), c = mesh.faces(f, 2);
    const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.faces.row(4 * f) << a, ab, ca;
    out.faces.row(4 * f + 1) << ab, b, bc;
    out.faces.row(4 * f + 2) << ca, bc, c;
    out.faces.row(4 * f + 3) << ab, bc, ca;
  }
  return out;
}

ReachMatrix FaceReaches(const TriangleMesh& mesh, int threads)
{
  const auto caster = CreateRayCaster("embree", mesh);
  ReferencePointParameters rp;
  rp.numberOfThreads = threads;
  const ReferencePoints refs =
    ComputeReferencePoints(mesh, ComputeFaceGeometry(mesh), BuildDualGraph(mesh), *caster, rp);
  VolumetricShapeImageParameters vp;
  vp.numberOfThreads = threads;
  return ComputeVolumetricShapeImages(mesh, refs.points, *caster, vp).reaches;
}

struct Errors
{
  double mean = 0.0, p90 = 0.0;
};

Errors Evaluate(const Geodesics& target, const std::vector<int>& found, const std::vector<int>& truth)
{
  std::vector<double> e;
  for (size_t v = 0; v < found.size(); v += 20)
    e.push_back(target.paths->Distances({ truth[v] })[found[v]] / target.diameter);
  Errors out;
  for (double x : e)
    out.mean += x / e.size();
  std::sort(e.begin(), e.end());
  out.p90 = e[std::min(e.size() - 1, static_cast<size_t>(std::ceil(0.9 * e.size())) - 1)];
  return out;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: BenchRegistration PSB_DIR [--models 1,2,3,4] [--threads N] "
                         "[--landmarks S] [--dimension K] [--sigma X]\n");
    return 2;
  }
  const std::string psb = argv[1];
  std::vector<int> models = { 1, 2, 3, 4 };
  SpectralRegistrationParameters params;
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string o = argv[i], v = argv[i + 1];
    if (o == "--models")
    {
      models.clear();
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ','))
        models.push_back(std::stoi(item));
    }
    else if (o == "--threads")
      params.numberOfThreads = std::stoi(v);
    else if (o == "--landmarks")
      params.numberOfLandmarks = std::stoi(v);
    else if (o == "--dimension")
      params.embeddingDimension = std::stoi(v);
    else if (o == "--root")
      params.vsiRootDifference = v == "1";
    else if (o == "--sigma")
      params.sigmaScale = std::stod(v);
    else
    {
      std::fprintf(stderr, "unknown option %s\n", o.c_str());
      return 2;
    }
  }
  if (!HasEmbree())
  {
    std::fprintf(stderr, "BenchRegistration needs the Embree backend\n");
    return 1;
  }
  MetricWeights geodesic = MetricWeights::Preset("geodesic");
  MetricWeights partAware = MetricWeights::Preset("registration");
  std::printf("landmarks %d, dimension %d, sigma %.2f x mean distance, ICP %d iterations, trim "
              "%.2f\n\n",
    params.numberOfLandmarks, params.embeddingDimension, params.sigmaScale, params.icpIterations,
    params.trimFraction);
  std::printf("| model | pair | source V | target V | metric | mean error | 90th pct | time (s) | "
              "of which embeddings |\n|---|---|---|---|---|---|---|---|---|\n");
  std::map<std::string, std::vector<Errors>> summary;
  for (int id : models)
  {
    const TriangleMesh mesh =
      TriangulatePolygons(ReadOffFile(psb + "/off/" + std::to_string(id) + ".off")).mesh;
    const std::string problem = CheckRegistrationMesh(mesh, params.embeddingDimension + 2);
    if (!problem.empty())
    {
      std::printf("| %d | skipped: %s |\n", id, problem.c_str());
      continue;
    }
    const Geodesics original(mesh);
    std::vector<int> identity(mesh.NumberOfVertices());
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      identity[v] = v;
    std::vector<int> subdivisionTruth;
    struct Pair
    {
      std::string kind, name;
      TriangleMesh source, target;
      std::vector<int> truth;
    };
    std::vector<Pair> pairs;
    for (int which = 0; which < 2; ++which)
    {
      const Limb limb = FindLimb(mesh, original, which);
      const std::string limbName = " limb " + std::to_string(which + 1);
      pairs.push_back({ "stretch", "stretch" + limbName, mesh, Stretch(mesh, limb, 1.5), identity });
      pairs.push_back({ "pose", "pose" + limbName, mesh, Bend(mesh, limb, 60.0), identity });
    }
    TriangleMesh fine = Subdivide(mesh, subdivisionTruth);
    pairs.push_back({ "remesh", "remesh", fine, mesh, subdivisionTruth });
    const ReachMatrix originalReaches = FaceReaches(mesh, params.numberOfThreads);
    for (const Pair& pair : pairs)
    {
      const bool sourceIsOriginal = pair.kind != "remesh";
      const ReachMatrix sourceReaches =
        sourceIsOriginal ? originalReaches : FaceReaches(pair.source, params.numberOfThreads);
      const ReachMatrix targetReaches =
        sourceIsOriginal ? FaceReaches(pair.target, params.numberOfThreads) : originalReaches;
      const Geodesics target(pair.target);
      for (const auto& [name, weights] :
        { std::make_pair(std::string("geodesic"), geodesic),
          std::make_pair(std::string("geodesic+VSI"), partAware) })
      {
        const auto start = std::chrono::steady_clock::now();
        double embeddingSeconds = -1.0; // when the progress reaches the ICP (0.8)
        const auto clock = [&](double f) {
          if (f >= 0.8 && embeddingSeconds < 0)
            embeddingSeconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          return true;
        };
        ShapeRegistration r;
        try
        {
          r = RegisterShapes(
            pair.source, sourceReaches, pair.target, targetReaches, weights, params, clock);
        }
        catch (const std::exception& error)
        {
          std::printf("| %d | %s | failed: %s |\n", id, pair.name.c_str(), error.what());
          continue;
        }
        const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const Errors e = Evaluate(target, r.registration.correspondence, pair.truth);
        summary[pair.kind + " " + name].push_back(e);
        std::printf("| %d | %s | %d | %d | %s | %.3f | %.3f | %.1f | %.1f |\n", id,
          pair.name.c_str(), pair.source.NumberOfVertices(), pair.target.NumberOfVertices(),
          name.c_str(), e.mean, e.p90, seconds, embeddingSeconds);
        std::fflush(stdout);
      }
    }
  }
  // A pair whose mean error exceeds kFlipError has (nearly always) matched the shape to its
  // mirror image: the left-right symmetry of a human is intrinsic, so neither metric can tell
  // the two apart; these are counted and also left out of a second mean.
  constexpr double kFlipError = 0.15;
  std::printf("\nMean over the pairs (geodesic error / geodesic diameter); \"flipped\": pairs "
              "with a mean error above %.2f (mirror-image matches), and the means without "
              "them:\n\n| pair | metric | pairs | mean error | mean 90th pct | flipped | mean "
              "error, not flipped | mean 90th pct, not flipped |\n|---|---|---|---|---|---|---|---|\n",
    kFlipError);
  for (const auto& [key, list] : summary)
  {
    double mean = 0, p90 = 0, meanKept = 0, p90Kept = 0;
    int flipped = 0;
    for (const Errors& e : list)
    {
      mean += e.mean / list.size();
      p90 += e.p90 / list.size();
      if (e.mean > kFlipError)
        ++flipped;
      else
      {
        meanKept += e.mean;
        p90Kept += e.p90;
      }
    }
    const int kept = static_cast<int>(list.size()) - flipped;
    const size_t space = key.find(' ');
    std::printf("| %s | %s | %zu | %.3f | %.3f | %d | %.3f | %.3f |\n", key.substr(0, space).c_str(),
      key.substr(space + 1).c_str(), list.size(), mean, p90, flipped,
      kept ? meanKept / kept : 0.0, kept ? p90Kept / kept : 0.0);
  }
  return 0;
}
