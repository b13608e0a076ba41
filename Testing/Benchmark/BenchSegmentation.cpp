// Segmentation on the Princeton Segmentation Benchmark subset: segments every mesh with the
// benchmark's k (nseg-by-model.txt), scores it against every human segmentation with the
// benchmark's metrics, and prints per-category and overall tables (markdown) for each
// configuration, its RI on the sets of positions of the split-half protocol (PsbSplitSets:
// positions 1-6, 7-12, 1-4 and 5-12 of every category), the per-category wins of the first
// configuration over the second, and a split report (the configuration of each family chosen on
// one set of positions, scored on the other: PsbSplitDirections).
//
//   BenchSegmentation PSB_DIR [--configs C1;C2;...] [--models 1,2,...] [--csv FILE] [--split]
//                     [--humans]        (also the humans' leave-one-out scores, same sets)
//                     [--smoothing N]   (reference-point smoothing passes, default the library's)
//                     [--rays N]        (reference-point cone rays per face, default the library's)
//                     [--fuzzy-sweep [--epsilons E1,E2,...] [--coverages C1,C2,...]
//                      [--cover-both]]
//
// --fuzzy-sweep (paper Fig. 8): for every fuzzy configuration, the fuzzy region of the same
// clustering (representatives and memberships do not depend on epsilon) at every epsilon
// (default 0.02,0.05,0.1,0.15,0.2: faces with p1 / (p1 + p2) <= 0.5 + epsilon), as a fraction
// of the area, and the share of the human boundaries it covers: the length of the dual edges
// whose two faces carry different labels in a human segmentation and at least one of which is
// fuzzy (a minimum cut inside the region can then run along it; with --cover-both, both
// faces), over the length of all such edges, averaged over the humans. Then the paper's own
// setting, "the smallest fuzzy region which covers any intended boundary": for every coverage
// C (default 0.5,0.75,0.9,1) the smallest epsilon whose region covers C of each human's
// boundaries, and that region's area. Tables per category, per mesh (the first two fuzzy
// configurations side by side) and on the sets of positions of the split-half protocol.
//
// A configuration is NAME=METHOD/ALPHA/BETA/GAMMA/SIGMA/LANDMARKS/REFINE[/FIT], METHOD
// spectral, fuzzy, or fuzzy-mean (fuzzy with each graph's edge weights divided by their mean
// instead of their maximum before the blend, Katz & Tal's normalisation), REFINE 0|1, FIT the
// VSI outlier weighting clipped|global|per-edge|none (default: the library's,
// VsiWeightTuning), optionally with @C for the outlier limit mu + C sigma (default 2), e.g.
// clipped@3, and optionally +medianN for N passes of the reach median filter
// (VsiWeightTuning::medianRings), e.g. none+median1; a clipped fit takes ~S for the slope above
// the limit (VsiWeightTuning::clipSlope), e.g. clipped@2~0.2+median1; a trailing ^P sets the
// cross-section exponent (VsiWeightParameters::crossSectionPower, default the library's), e.g.
// clipped^0 for every pair alike. METHOD diffusion@T is the spectral segmentation of the
// diffusion distance (DiffusionDistance.h) at time tau = T: the dual edge (f, g) weighs
// |psi(f) - psi(g)| in the diffusion embedding, divided by the largest (ALPHA, BETA, GAMMA are
// ignored), so that the landmark Dijkstras sum diffusion steps along the surface; the
// embedding is computed once per mesh at the smallest T and scaled to the others. Without
// --configs: the part-aware metric (paper weights, the library's defaults) and the tuned
// geodesic-angular baseline (0.2, 0.8, sigma 0.15), spectral and fuzzy. The metric's ray
// casting runs once per mesh and is shared by all configurations.
#include "DiffusionDistance.h"
#include "DualGraph.h"
#include "FuzzySegmentation.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "PsbSubset.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "SegmentationEvaluation.h"
#include "SegmentationInternal.h"
#include "SpectralSegmentation.h"
#include "VolumetricShapeImage.h"
#include "VsiWeightsInternal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace partaware;

namespace
{
struct Config
{
  std::string name;
  std::string method = "spectral";
  MetricWeights weights;
  double sigma = SpectralSegmentationTuning().sigmaScale;
  int landmarks = SpectralSegmentationParameters().numberOfLandmarks;
  bool refine = true;
  VsiGaussianFit fit = VsiWeightTuning().fit;
  double deviations = VsiWeightTuning().outlierDeviations;
  int medianRings = VsiWeightTuning().medianRings;
  double clipSlope = VsiWeightTuning().clipSlope;
  double crossSection = VsiWeightParameters().crossSectionPower;
  double diffusionTime = 0.0; ///< > 0: METHOD diffusion@T

  /// The VSI weights of this configuration are shared with the others of the same key.
  std::string VsiKey() const
  {
    std::ostringstream key;
    key << static_cast<int>(fit) << '/' << deviations << '/' << medianRings << '/' << clipSlope
        << '/' << crossSection;
    return key.str();
  }
};

Config ParseConfig(const std::string& text)
{
  Config c;
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw std::invalid_argument("config needs NAME=...: " + text);
  c.name = text.substr(0, eq);
  std::vector<std::string> f;
  std::stringstream ss(text.substr(eq + 1));
  std::string item;
  while (std::getline(ss, item, '/'))
    f.push_back(item);
  if (f.size() != 7 && f.size() != 8)
    throw std::invalid_argument("config needs 7 or 8 fields: " + text);
  if (f.size() == 8 && f[7].find("^") != std::string::npos)
  {
    c.crossSection = std::stod(f[7].substr(f[7].find('^') + 1));
    f[7] = f[7].substr(0, f[7].find('^'));
  }
  if (f.size() == 8 && f[7].find("+median") != std::string::npos)
  {
    c.medianRings = std::stoi(f[7].substr(f[7].find("+median") + 7));
    f[7] = f[7].substr(0, f[7].find("+median"));
  }
  if (f.size() == 8 && f[7].find('~') != std::string::npos)
  {
    c.clipSlope = std::stod(f[7].substr(f[7].find('~') + 1));
    f[7] = f[7].substr(0, f[7].find('~'));
  }
  if (f.size() == 8 && f[7].find('@') != std::string::npos)
    c.deviations = std::stod(f[7].substr(f[7].find('@') + 1));
  if (f.size() == 8)
  {
    const std::string fit = f[7].substr(0, f[7].find('@'));
    if (fit == "none")
      c.fit = VsiGaussianFit::None;
    else if (fit == "global")
      c.fit = VsiGaussianFit::Global;
    else if (fit == "clipped")
      c.fit = VsiGaussianFit::Clipped;
    else if (fit == "per-edge")
      c.fit = VsiGaussianFit::PerEdge;
    else
      throw std::invalid_argument("unknown VSI fit " + fit + " in " + text);
  }
  c.method = f[0];
  if (c.method.rfind("diffusion@", 0) == 0)
  {
    c.diffusionTime = std::stod(c.method.substr(10));
    c.method = "spectral";
    if (!(c.diffusionTime > 0.0 && c.diffusionTime <= 100.0))
      throw std::invalid_argument("diffusion time outside (0, 100] in " + text);
  }
  if (c.method != "spectral" && c.method != "fuzzy" && c.method != "fuzzy-mean")
    throw std::invalid_argument("unknown method " + c.method + " in " + text);
  c.weights.geodesic = std::stod(f[1]);
  c.weights.angular = std::stod(f[2]);
  c.weights.vsi = c.diffusionTime > 0.0 ? 0.0 : std::stod(f[3]);
  c.weights.sdf = 0;
  c.sigma = std::stod(f[4]);
  c.landmarks = std::stoi(f[5]);
  c.refine = f[6] == "1";
  if (c.diffusionTime > 0.0)
  {
    c.weights = MetricWeights::Preset("geodesic"); // unused: a valid blend for Validate()
  }
  const std::string invalid = c.weights.Validate();
  if (!invalid.empty())
    throw std::invalid_argument(c.name + ": " + invalid);
  return c;
}


struct Row
{
  int model;
  std::string category;
  SegmentationScores scores;
  double seconds; // segmentation only
  int parts;
  double fuzzyArea = NAN; // fuzzy method: area fraction of the fuzzy region (paper Fig. 8)
  // --fuzzy-sweep, per epsilon: area fraction and human-boundary coverage of the fuzzy region;
  // per coverage: the smallest epsilon reaching it and the area fraction there (humans' mean)
  std::vector<double> areaAtEpsilon, coverageAtEpsilon, epsilonAtCoverage, areaAtCoverage;
};

/// The fuzzy region of one clustering swept over epsilon (see --fuzzy-sweep above): fills the
/// sweep fields of `row` from the memberships (#F by k) of FuzzySegmentation().
void SweepFuzzyRegion(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const DualGraph& graph, const Eigen::MatrixXd& memberships,
  const std::vector<std::vector<int>>& references, const std::vector<double>& epsilons,
  const std::vector<double>& coverages, bool coverBoth, Row& row)
{
  const int nf = mesh.NumberOfFaces();
  // score s(f) = p1 / (p1 + p2); the face is fuzzy at epsilon when s(f) <= 0.5 + epsilon
  std::vector<double> score(nf, 1.0);
  for (int f = 0; f < nf; ++f)
  {
    double p1 = 0.0, p2 = 0.0;
    for (Eigen::Index j = 0; j < memberships.cols(); ++j)
    {
      const double p = memberships(f, j);
      if (p > p1)
      {
        p2 = p1;
        p1 = p;
      }
      else if (p > p2)
        p2 = p;
    }
    if (p1 > 0.0)
      score[f] = p1 / (p1 + p2);
  }
  const double totalArea = geometry.areas.sum();
  std::vector<int> byScore(nf);
  for (int f = 0; f < nf; ++f)
    byScore[f] = f;
  std::sort(byScore.begin(), byScore.end(), [&](int a, int b) { return score[a] < score[b]; });
  std::vector<double> sortedScore(nf), areaBelow(nf); // area of the faces up to and with i
  double acc = 0.0;
  for (int i = 0; i < nf; ++i)
  {
    sortedScore[i] = score[byScore[i]];
    acc += geometry.areas[byScore[i]];
    areaBelow[i] = acc;
  }
  const auto areaAt = [&](double threshold) {
    const auto it = std::upper_bound(sortedScore.begin(), sortedScore.end(), threshold);
    const long n = it - sortedScore.begin();
    return n == 0 ? 0.0 : areaBelow[n - 1] / totalArea;
  };
  row.areaAtEpsilon.clear();
  for (double e : epsilons)
    row.areaAtEpsilon.push_back(areaAt(0.5 + e));
  row.coverageAtEpsilon.assign(epsilons.size(), 0.0);
  row.epsilonAtCoverage.assign(coverages.size(), 0.0);
  row.areaAtCoverage.assign(coverages.size(), 0.0);
  int humans = 0;
  for (const std::vector<int>& ref : references)
  {
    // (threshold at which the edge is covered, its length) of every human-boundary dual edge
    std::vector<std::pair<double, double>> edges;
    double length = 0.0;
    for (int e = 0; e < graph.NumberOfEdges(); ++e)
    {
      const int a = graph.edges[e][0], b = graph.edges[e][1];
      if (ref[a] == ref[b])
        continue;
      const double len = (mesh.vertices.row(graph.sharedEdges[e][0]) -
        mesh.vertices.row(graph.sharedEdges[e][1])).norm();
      edges.emplace_back(
        coverBoth ? std::max(score[a], score[b]) : std::min(score[a], score[b]), len);
      length += len;
    }
    if (edges.empty() || !(length > 0.0))
      continue;
    ++humans;
    std::sort(edges.begin(), edges.end());
    for (size_t i = 0; i < epsilons.size(); ++i)
    {
      double covered = 0.0;
      for (const auto& [t, len] : edges)
        if (t <= 0.5 + epsilons[i])
          covered += len;
      row.coverageAtEpsilon[i] += covered / length;
    }
    for (size_t i = 0; i < coverages.size(); ++i)
    {
      double covered = 0.0, threshold = edges.back().first;
      for (const auto& [t, len] : edges)
      {
        covered += len;
        if (covered >= coverages[i] * length * (1.0 - 1e-12))
        {
          threshold = t;
          break;
        }
      }
      row.epsilonAtCoverage[i] += threshold - 0.5;
      row.areaAtCoverage[i] += areaAt(threshold);
    }
  }
  for (double& x : row.coverageAtEpsilon)
    x = humans ? x / humans : NAN;
  for (double& x : row.epsilonAtCoverage)
    x = humans ? x / humans : NAN;
  for (double& x : row.areaAtCoverage)
    x = humans ? x / humans : NAN;
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Mean
{
  double ri = 0, cd = 0, hd = 0, gce = 0, lce = 0, sec = 0;
  int n = 0, ncd = 0;
  void Add(const Row& r)
  {
    ri += r.scores.randIndexError;
    hd += r.scores.hammingDistance;
    gce += r.scores.globalConsistencyError;
    lce += r.scores.localConsistencyError;
    sec += r.seconds;
    if (r.scores.hasCutDiscrepancy)
    {
      cd += r.scores.cutDiscrepancy;
      ++ncd;
    }
    ++n;
  }
  double RI() const { return n ? ri / n : NAN; }
};
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s PSB_DIR [--configs C1;C2] [--models 1,2] [--csv F] [--split] [--humans]\n", argv[0]);
    return 2;
  }
  const std::string psb = argv[1];
  if (!fs::is_directory(psb + "/off") || !fs::is_directory(psb + "/seg"))
  {
    std::fprintf(stderr, "%s: %s is not a benchmark folder (no off/ and seg/ in it)\n", argv[0],
      psb.c_str());
    return 2;
  }
  std::vector<Config> configs;
  std::vector<int> models;
  std::string csvPath;
  bool split = false;
  bool humans = false;
  bool fuzzySweep = false;
  bool coverBoth = false;
  std::vector<double> epsilons = { 0.02, 0.05, 0.1, 0.15, 0.2 };
  std::vector<double> coverages = { 0.5, 0.75, 0.9, 1.0 };
  const auto numbers = [](const std::string& text) {
    std::vector<double> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
      out.push_back(std::stod(item));
    return out;
  };
  ReferencePointParameters referenceParameters;
  for (int i = 2; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--smoothing" && i + 1 < argc)
    {
      referenceParameters.smoothingIterations = std::stoi(argv[++i]);
      continue;
    }
    if (a == "--rays" && i + 1 < argc)
    {
      referenceParameters.numberOfRays = std::stoi(argv[++i]);
      continue;
    }
    if (a == "--configs" && i + 1 < argc)
    {
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ';'))
        if (!item.empty())
          configs.push_back(ParseConfig(item));
    }
    else if (a == "--models" && i + 1 < argc)
    {
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ','))
        models.push_back(std::stoi(item));
    }
    else if (a == "--csv" && i + 1 < argc)
      csvPath = argv[++i];
    else if (a == "--split")
      split = true;
    else if (a == "--humans")
      humans = true;
    else if (a == "--fuzzy-sweep")
      fuzzySweep = true;
    else if (a == "--cover-both")
      coverBoth = true;
    else if (a == "--epsilons" && i + 1 < argc)
      epsilons = numbers(argv[++i]);
    else if (a == "--coverages" && i + 1 < argc)
      coverages = numbers(argv[++i]);
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (configs.empty())
  {
    configs.push_back(ParseConfig("part-aware=spectral/0.01/0.195/0.795/0.3/200/1"));
    configs.push_back(ParseConfig("geodesic-angular=spectral/0.2/0.8/0/0.15/200/1"));
    configs.push_back(ParseConfig("part-aware-fuzzy=fuzzy/0.01/0.195/0.795/0.3/200/1"));
    configs.push_back(ParseConfig("geodesic-angular-fuzzy=fuzzy/0.2/0.8/0/0.15/200/1"));
  }
  const std::vector<int> nseg = bench::ReadBenchmarkParts(psb);
  if (models.empty())
    models = bench::ListModels(psb);
  std::map<std::string, std::vector<Row>> rows;
  std::vector<Row> humanRows; // --humans: HumansLeaveOneOut per model
  double metricSeconds = 0;
  std::ofstream csv;
  if (!csvPath.empty())
  {
    csv.open(csvPath);
    csv << "config,model,category,parts,ri,cd,hd,gce,lce,seconds\n";
  }
  for (int model : models)
  {
    const std::string category = bench::PsbCategory(model);
    const std::string id = std::to_string(model);
    const TriangleMesh mesh = TriangulatePolygons(ReadOffFile(psb + "/off/" + id + ".off")).mesh;
    const std::vector<std::vector<int>> references =
      bench::ReadHumanSegmentations(psb, model, mesh.NumberOfFaces());
    const int k = nseg.at(model - 1);
    if (humans)
    {
      humanRows.push_back(Row{ model, category, bench::HumansLeaveOneOut(mesh, references), 0.0,
        static_cast<int>(references.size()) });
      std::fprintf(stderr, "%-20s model %3d (%s): %zu humans, leave-one-out RI %.4f\n", "humans",
        model, category.c_str(), references.size(), humanRows.back().scores.randIndexError);
      if (csv)
        csv << "humans," << model << "," << category << "," << references.size() << ","
            << humanRows.back().scores.randIndexError << ",,,,,\n";
    }

    const double t0 = Now();
    const FaceGeometry geometry = ComputeFaceGeometry(mesh);
    const DualGraph graph = BuildDualGraph(mesh);
    EdgeWeightSet terms = SurfaceEdgeWeights(mesh, geometry, graph);
    bool needVsi = false;
    for (const Config& c : configs)
      needVsi = needVsi || c.weights.vsi > 0;
    std::map<std::string, Eigen::VectorXd> vsiByFit; // by Config::VsiKey()
    if (needVsi)
    {
      const auto caster = CreateRayCaster("embree", mesh);
      const ReferencePoints refs =
        ComputeReferencePoints(mesh, geometry, graph, *caster, referenceParameters);
      const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(
        mesh, refs.points, *caster, VolumetricShapeImageParameters());
      for (const Config& c : configs)
      {
        const std::string key = c.VsiKey();
        if (c.weights.vsi > 0 && !vsiByFit.count(key))
        {
          VsiWeightTuning vp;
          vp.fit = c.fit;
          vp.outlierDeviations = c.deviations;
          vp.medianRings = c.medianRings;
          vp.clipSlope = c.clipSlope;
          vp.crossSectionPower = c.crossSection;
          vp.centroids = &geometry.centroids;
          vsiByFit[key] = NormalizeWeights(VsiWeights(vsi.reaches, graph, vp));
        }
      }
    }
    const double metricTime = Now() - t0;
    metricSeconds += metricTime;
    // diffusion@T: the embedding once at the smallest T, the edge steps at every T
    std::map<double, Eigen::VectorXd> diffusionWeights;
    double diffusionTime = 0.0;
    {
      std::vector<double> times;
      for (const Config& c : configs)
        if (c.diffusionTime > 0.0)
          times.push_back(c.diffusionTime);
      std::sort(times.begin(), times.end());
      if (!times.empty())
      {
        const double d0 = Now();
        DiffusionParameters dp;
        dp.time = times.front();
        const DiffusionEmbedding e = ComputeDiffusionEmbedding(mesh, dp);
        for (double tau : times)
        {
          const Eigen::ArrayXd scale =
            (-e.eigenvalues.array() * (tau / e.eigenvalues(0) - e.time)).exp();
          Eigen::VectorXd w(graph.NumberOfEdges());
          for (int edge = 0; edge < graph.NumberOfEdges(); ++edge)
          {
            const int f = graph.edges[edge][0], g = graph.edges[edge][1];
            w[edge] =
              ((e.coordinates.row(f) - e.coordinates.row(g)).array() * scale.transpose()).matrix().norm();
          }
          diffusionWeights[tau] = NormalizeWeights(w);
        }
        diffusionTime = Now() - d0;
      }
    }
    for (const Config& c : configs)
    {
      if (c.weights.vsi > 0)
        terms.vsi = vsiByFit.at(c.VsiKey());
      EdgeWeightSet byMean = terms;
      if (c.method == "fuzzy-mean")
        for (Eigen::VectorXd* t : { &byMean.geodesic, &byMean.angular, &byMean.vsi })
          if (t->size() > 0 && t->mean() > 0.0)
            *t /= t->mean();
      const Eigen::VectorXd w = c.diffusionTime > 0.0
        ? diffusionWeights.at(c.diffusionTime)
        : BlendEdgeWeights(c.method == "fuzzy-mean" ? byMean : terms, c.weights);
      const double s0 = Now();
      std::vector<int> labels;
      int parts = 0;
      double fuzzyArea = NAN;
      Row sweep;
      if (c.method == "spectral")
      {
        SpectralSegmentationParameters p;
        p.numberOfParts = k;
        p.numberOfLandmarks = c.landmarks;
        SpectralSegmentationTuning t;
        t.sigmaScale = c.sigma;
        t.refineBoundaries = c.refine;
        const SpectralSegmentationResult r = SpectralSegmentation(graph, geometry, w, p, t);
        labels = r.labels;
        parts = r.numberOfParts;
      }
      else
      {
        FuzzySegmentationParameters p;
        p.numberOfParts = k;
        p.numberOfLandmarks = c.landmarks;
        const FuzzySegmentationResult r = FuzzySegmentation(graph, geometry, w, p);
        labels = r.labels;
        parts = r.numberOfParts;
        double inside = 0.0;
        for (int f = 0; f < mesh.NumberOfFaces(); ++f)
          inside += r.fuzzyMask[f] ? geometry.areas[f] : 0.0;
        fuzzyArea = inside / geometry.areas.sum();
        if (fuzzySweep)
          SweepFuzzyRegion(mesh, geometry, graph, r.memberships, references, epsilons, coverages,
            coverBoth, sweep);
      }
      const double seconds = Now() - s0 + (c.weights.vsi > 0 ? metricTime : 0.0) +
        (c.diffusionTime > 0.0 ? diffusionTime : 0.0);
      Row row{ model, category, EvaluateAgainstReferences(mesh, labels, references), seconds, parts,
        fuzzyArea, sweep.areaAtEpsilon, sweep.coverageAtEpsilon, sweep.epsilonAtCoverage,
        sweep.areaAtCoverage };
      rows[c.name].push_back(row);
      std::fprintf(stderr, "%-20s model %3d (%s, %d faces, k %d): parts %d, RI %.4f, %.2f s\n",
        c.name.c_str(), model, category.c_str(), mesh.NumberOfFaces(), k, parts,
        row.scores.randIndexError, seconds);
      if (csv)
        csv << c.name << "," << model << "," << category << "," << parts << ","
            << row.scores.randIndexError << ","
            << (row.scores.hasCutDiscrepancy ? row.scores.cutDiscrepancy : NAN) << ","
            << row.scores.hammingDistance << "," << row.scores.globalConsistencyError << ","
            << row.scores.localConsistencyError << "," << seconds << "\n";
    }
  }

  // per category and overall
  std::vector<std::string> categories;
  for (int model : models)
  {
    const std::string c = bench::PsbCategory(model);
    if (std::find(categories.begin(), categories.end(), c) == categories.end())
      categories.push_back(c);
  }
  for (const Config& c : configs)
  {
    char metric[96];
    if (c.diffusionTime > 0.0)
      std::snprintf(metric, sizeof(metric), "diffusion tau %.3g", c.diffusionTime);
    else
      std::snprintf(metric, sizeof(metric), "alpha %.3g beta %.3g gamma %.3g", c.weights.geodesic,
        c.weights.angular, c.weights.vsi);
    std::printf("\n### %s (%s, %s, sigma %.3g, %d landmarks, refine %d)\n\n", c.name.c_str(),
      c.method.c_str(), metric, c.sigma, c.landmarks, c.refine ? 1 : 0);
    std::printf("| category | models | RI | CD | HD | GCE | LCE | s/mesh |\n|---|---|---|---|---|---|---|---|\n");
    Mean all;
    for (const std::string& cat : categories)
    {
      Mean m;
      for (const Row& r : rows[c.name])
        if (r.category == cat)
        {
          m.Add(r);
          all.Add(r);
        }
      std::printf("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f |\n", cat.c_str(), m.n,
        m.RI(), m.ncd ? m.cd / m.ncd : NAN, m.hd / m.n, m.gce / m.n, m.lce / m.n, m.sec / m.n);
    }
    std::printf("| **all** | %d | **%.3f** | %.3f | %.3f | %.3f | %.3f | %.2f |\n", all.n, all.RI(),
      all.ncd ? all.cd / all.ncd : NAN, all.hd / all.n, all.gce / all.n, all.lce / all.n,
      all.sec / all.n);
    int onePiece = 0;
    for (const Row& r : rows[c.name])
      onePiece += r.parts <= 1 ? 1 : 0;
    std::printf("\nmeshes left in one piece: %d\n", onePiece);
    if (c.method != "spectral")
    {
      double area = 0.0;
      for (const Row& r : rows[c.name])
        area += r.fuzzyArea;
      std::printf("fuzzy region (epsilon %.2f, before the minimum cut): %.1f %% of the surface "
                  "area on average\n",
        FuzzySegmentationParameters().epsilon, 100.0 * area / rows[c.name].size());
    }
  }
  if (fuzzySweep)
  {
    std::vector<const Config*> fuzzy;
    for (const Config& c : configs)
      if (c.method != "spectral")
        fuzzy.push_back(&c);
    // mean of field(row)[i] over the rows of a configuration that `keep` accepts
    using Field = std::vector<double> Row::*;
    const auto mean = [&](const Config& c, Field field, size_t i, auto keep) {
      double sum = 0.0;
      int n = 0;
      for (const Row& r : rows[c.name])
        if (keep(r) && std::isfinite((r.*field)[i]))
        {
          sum += (r.*field)[i];
          ++n;
        }
      return n ? sum / n : NAN;
    };
    std::vector<std::string> cats = categories;
    cats.push_back("**all**");
    // one table: a row per category (and all), a column per entry of `columns`, cells
    // "100 * mean(x) / scale * mean(y)" with format `cell`
    const auto table = [&](const Config& c, const std::string& title, const char* header,
                         const std::vector<double>& columns, double headerScale, Field x,
                         Field y, double yScale, const char* cell) {
      std::printf("\n### %s\n\n| category | models |", title.c_str());
      for (double v : columns)
        std::printf(header, headerScale * v);
      std::printf("\n|---|---|");
      for (size_t i = 0; i < columns.size(); ++i)
        std::printf("---|");
      std::printf("\n");
      for (const std::string& cat : cats)
      {
        const auto keep = [&](const Row& r) { return cat == "**all**" || r.category == cat; };
        int n = 0;
        for (const Row& r : rows[c.name])
          n += keep(r) ? 1 : 0;
        std::printf("| %s | %d |", cat.c_str(), n);
        for (size_t i = 0; i < columns.size(); ++i)
          std::printf(cell, 100.0 * mean(c, x, i, keep), yScale * mean(c, y, i, keep));
        std::printf("\n");
      }
    };
    for (const Config* c : fuzzy)
    {
      table(*c, "Fuzzy region of " + c->name + " by epsilon (area % / human-boundary coverage %)",
        " eps %.2f |", epsilons, 1.0, &Row::areaAtEpsilon, &Row::coverageAtEpsilon, 100.0,
        " %.1f / %.1f |");
      table(*c,
        "Smallest fuzzy region of " + c->name +
          " covering a share of the human boundaries (area % / epsilon)",
        " cover %.0f %% |", coverages, 100.0, &Row::areaAtCoverage, &Row::epsilonAtCoverage, 1.0,
        " %.1f / %.3f |");
    }
    if (fuzzy.size() >= 2)
    {
      const Config& a = *fuzzy[0];
      const Config& b = *fuzzy[1];
      const size_t e05 = std::find(epsilons.begin(), epsilons.end(), 0.05) - epsilons.begin();
      const size_t eAt = e05 < epsilons.size() ? e05 : 0;
      const size_t c90 = std::find(coverages.begin(), coverages.end(), 0.9) - coverages.begin();
      const size_t cAt = c90 < coverages.size() ? c90 : coverages.size() - 1;
      std::printf("\n### Fuzzy region per mesh: %s (A) against %s (B), area %% and coverage %% "
                  "at eps %.2f; area %% at coverage %.0f %%\n\n"
                  "| model | category | k | area A | area B | cover A | cover B | "
                  "area A at cover | area B at cover | eps A at cover | eps B at cover |\n"
                  "|---|---|---|---|---|---|---|---|---|---|---|\n",
        a.name.c_str(), b.name.c_str(), epsilons[eAt], 100.0 * coverages[cAt]);
      const std::vector<Row>& ra = rows[a.name];
      const std::vector<Row>& rb = rows[b.name];
      int smallerAtEpsilon = 0;
      std::vector<int> smallerAtCoverage(coverages.size(), 0);
      for (size_t m = 0; m < ra.size() && m < rb.size(); ++m)
      {
        std::printf("| %d | %s | %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.3f | %.3f |\n",
          ra[m].model,
          ra[m].category.c_str(), nseg.at(ra[m].model - 1), 100.0 * ra[m].areaAtEpsilon[eAt],
          100.0 * rb[m].areaAtEpsilon[eAt], 100.0 * ra[m].coverageAtEpsilon[eAt],
          100.0 * rb[m].coverageAtEpsilon[eAt], 100.0 * ra[m].areaAtCoverage[cAt],
          100.0 * rb[m].areaAtCoverage[cAt], ra[m].epsilonAtCoverage[cAt],
          rb[m].epsilonAtCoverage[cAt]);
        smallerAtEpsilon += ra[m].areaAtEpsilon[eAt] < rb[m].areaAtEpsilon[eAt] ? 1 : 0;
        for (size_t i = 0; i < coverages.size(); ++i)
          smallerAtCoverage[i] += ra[m].areaAtCoverage[i] < rb[m].areaAtCoverage[i] ? 1 : 0;
      }
      std::printf("\n%s's fuzzy region is the smaller on %d of %zu meshes at eps %.2f;",
        a.name.c_str(), smallerAtEpsilon, ra.size(), epsilons[eAt]);
      for (size_t i = 0; i < coverages.size(); ++i)
        std::printf(" %d at coverage %.0f %%%s", smallerAtCoverage[i], 100.0 * coverages[i],
          i + 1 < coverages.size() ? "," : "\n");
      std::printf("\n### Mean area %% of the smallest fuzzy region covering a share of the "
                  "human boundaries, on the sets of positions\n\n| configuration | set | models |");
      for (double cv : coverages)
        std::printf(" cover %.0f %% |", 100.0 * cv);
      std::printf(" area at eps %.2f |\n|---|---|---|", epsilons[eAt]);
      for (size_t i = 0; i <= coverages.size(); ++i)
        std::printf("---|");
      std::printf("\n");
      for (const Config* c : fuzzy)
        for (const auto& set : bench::PsbSplitSets())
        {
          const auto keep = [&](const Row& r) { return set.Contains(r.model); };
          int n = 0;
          for (const Row& r : rows[c->name])
            n += keep(r) ? 1 : 0;
          std::printf("| %s | %s | %d |", c->name.c_str(), set.name.c_str(), n);
          for (size_t i = 0; i < coverages.size(); ++i)
            std::printf(" %.1f |", 100.0 * mean(*c, &Row::areaAtCoverage, i, keep));
          std::printf(" %.1f |\n", 100.0 * mean(*c, &Row::areaAtEpsilon, eAt, keep));
        }
    }
  }
  // RI on the sets of positions of the split-half protocol, every configuration (and the humans)
  {
    const auto& sets = bench::PsbSplitSets();
    std::printf("\n### RI on the sets of positions (PsbSplitSets)\n\n| configuration | all |");
    for (const auto& set : sets)
      std::printf(" %s |", set.name.c_str());
    std::printf("\n|---|---|");
    for (size_t i = 0; i < sets.size(); ++i)
      std::printf("---|");
    std::printf("\n");
    const auto line = [&](const std::string& name, const std::vector<Row>& rs) {
      Mean all;
      for (const Row& r : rs)
        all.Add(r);
      std::printf("| %s | %.4f (%d) |", name.c_str(), all.RI(), all.n);
      for (const auto& set : sets)
      {
        Mean m;
        for (const Row& r : rs)
          if (set.Contains(r.model))
            m.Add(r);
        std::printf(" %.4f (%d) |", m.RI(), m.n);
      }
      std::printf("\n");
    };
    for (const Config& c : configs)
      line(c.name, rows[c.name]);
    if (humans)
      line("humans, leave one out", humanRows);
  }
  if (configs.size() >= 2)
  {
    int wins = 0;
    for (const std::string& cat : categories)
    {
      Mean a, b;
      for (const Row& r : rows[configs[0].name])
        if (r.category == cat)
          a.Add(r);
      for (const Row& r : rows[configs[1].name])
        if (r.category == cat)
          b.Add(r);
      wins += a.RI() < b.RI() ? 1 : 0;
    }
    std::printf("\n%s has the lower RI in %d of %zu categories against %s\n",
      configs[0].name.c_str(), wins, categories.size(), configs[1].name.c_str());
  }
  if (split)
  {
    const auto& sets = bench::PsbSplitSets();
    std::printf("\n### Split: choose the configuration on one set of positions, score on the other\n\n");
    std::printf("| family | tuned on | chosen | RI on tuning set | scored on | RI there |\n|---|---|---|---|---|---|\n");
    for (const std::string family : { "part-aware", "geodesic-angular", "diffusion" })
      for (const auto& [tune, score] : bench::PsbSplitDirections())
      {
        std::string best;
        double bestRI = 1e9, heldOut = NAN;
        for (const Config& c : configs)
        {
          if (c.name.rfind(family, 0) != 0)
            continue;
          Mean t, h;
          for (const Row& r : rows[c.name])
          {
            if (sets[tune].Contains(r.model))
              t.Add(r);
            if (sets[score].Contains(r.model))
              h.Add(r);
          }
          if (t.RI() < bestRI)
          {
            bestRI = t.RI();
            best = c.name;
            heldOut = h.RI();
          }
        }
        if (!best.empty())
          std::printf("| %s | %s | %s | %.4f | %s | %.4f |\n", family.c_str(),
            sets[tune].name.c_str(), best.c_str(), bestRI, sets[score].name.c_str(), heldOut);
      }
  }
  std::printf("\nmetric (reference points + VSIs + weights), total: %.1f s over %zu meshes\n",
    metricSeconds, models.size());
  return 0;
}
