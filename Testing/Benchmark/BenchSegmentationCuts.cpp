// The spectral segmentation's last stage (SegmentSpectralEmbedding: where the cuts go, k
// honoured, automatic k) over grids of its constants, metrics and kernel widths, scored on the
// Princeton Segmentation Benchmark subset with the split-half protocol (PsbSplitSets in
// PsbSubset.h: positions 1-6 of every category against 7-12, 1-4 against 5-12); the
// geodesic-angular baseline is one more metric of the grid.
//
// Run mode: segments every mesh for every (metric, sigma, variant) and appends one CSV row per
// configuration and model to RESULTS (rows already there are skipped, so a grid can grow over
// several runs). The expensive intermediates are cached under CACHE (outside the repository):
// the normalised geodesic / angular / VSI edge weights of every mesh (reference points, VSIs
// and their weights with the library's defaults, so a CACHE is stale once those change), the
// landmark distance rows of every metric and the spectral embedding of every (metric, sigma).
//
//   BenchSegmentationCuts run PSB_DIR CACHE RESULTS [--models 1,2,...]
//       [--metrics NAME=A,B,C;...]   (default part-aware=0.01,0.195,0.795)
//       [--sigmas 0.3,...]           (sigma scales; default the library's)
//       [--variants NAME=SPEC;...]   (default lib=hier; "none": no segmentation, e.g. with
//                                     --humans alone)
//       [--landmarks S] [--no-row-cache] [--no-embedding-cache]
//       [--rays N] [--recentring N] [--vsi-subset CELL]
//                                    (reference points and VSIs other than the library's
//                                     defaults: the edge weights of a CACHE are made with one
//                                     setting, so each setting needs a CACHE of its own)
//       [--humans]                   (also rows "humans": HumansLeaveOneOut of every model)
//       [--labels DIR]               (also writes the labels of every run to
//                                     DIR/CONFIG/MODEL.seg, "/" in CONFIG as "+")
//
// A variant SPEC is "hier" (SegmentSpectralEmbedding, PartHierarchy.h, with the library's
// constants) followed by KEY:VALUE settings of SpectralSegmentationTuning
// (SegmentationInternal.h) and of the parameters:
//   auto:1            automatic k instead of the benchmark's;  tau:X autoThreshold;
//                     wall:X autoWallStrength
//   over:X            overSegmentation;  maxkm:N maxKMeansClusters
//   lambda:X          metricStrength;  b:X lengthExponent;  q:X areaExponent
//   swaps:N           maxSwaps;  margin:X swapMargin;  minsplit:X minSplitAreaFraction
//   eps:X             refineEpsilon;  mpa:X minPartAreaFraction;  refine:0|1
//   seeds:N           splitSeeds;  snap:X snapBand (0: no snap)
//   maxparts:N        maxParts (upper bound of the automatic k)
//   kmseed:N          seed of the k-means++ initialisations
//   k:N               N parts instead of the benchmark's k (the RI of every k, for the
//                     analysis of an automatic k)
//   scores:1          with auto:1, appends to RESULTS.scores the worst boundary score at
//                     every count of the automatic k's merges (CONFIG,MODEL,COUNT:SCORE,...),
//                     and to RESULTS.walls the weakest part wall of every count it tried
// Configuration name in the CSV: METRIC/sSIGMA/VARIANT.
//
// Report mode: reads RESULTS and prints markdown tables.
//   BenchSegmentationCuts report RESULTS --family NAME=REGEX [--family ...]
//       [--baseline CONFIG] [--auto-hist CONFIG ...] [--compare FAMILY_A,FAMILY_B]
//       [--no-categories] [--grid]
// For each family (the configurations whose name matches REGEX, the grid): the configuration
// chosen on each set of positions and its RI on the other set (PsbSplitDirections: 1-6 -> 7-12,
// 7-12 -> 1-6, 1-4 -> 5-12, 5-12 -> 1-4); the one chosen on all models with its RI on every
// set and its per-category table (RI, CD, HD, GCE, LCE); its per-category wins against
// --baseline. --grid also lists every configuration of the family with its RI on every set.
// The humans' leave-one-out RI on the same sets is printed when RESULTS holds "humans" rows. --auto-hist prints the histogram of parts - k (benchmark k = mode
// of the human segment counts). --compare prints, per category, the two families' chosen
// configurations (on all models) and the margin.
#include "DualGraph.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "PsbSubset.h"
#include "Landmarks.h"
#include "PartHierarchy.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "ResultsCsv.h"
#include "SegIO.h"
#include "SegmentationEvaluation.h"
#include "SegmentationInternal.h"
#include "SpectralEmbedding.h"
#include "SpectralSegmentation.h"
#include "VolumetricShapeImage.h"
#include "VsiWeights.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace partaware;

namespace
{


std::string Category(int model)
{
  return bench::PsbCategory(model);
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

using bench::ReadResults;
using bench::ResultRow;
using bench::Split;

// ---- binary cache files: int32 rows, int32 cols, then doubles row-major ----

template <class M>
void WriteMatrix(const std::string& path, const M& m)
{
  fs::create_directories(fs::path(path).parent_path());
  const std::string tmp = path + ".tmp";
  std::ofstream out(tmp, std::ios::binary);
  const int rows = static_cast<int>(m.rows()), cols = static_cast<int>(m.cols());
  out.write(reinterpret_cast<const char*>(&rows), sizeof rows);
  out.write(reinterpret_cast<const char*>(&cols), sizeof cols);
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < cols; ++c)
    {
      const double v = m(r, c);
      out.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  out.close();
  fs::rename(tmp, path);
}

template <class M>
bool ReadMatrix(const std::string& path, M& m)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  int rows = 0, cols = 0;
  in.read(reinterpret_cast<char*>(&rows), sizeof rows);
  in.read(reinterpret_cast<char*>(&cols), sizeof cols);
  m.resize(rows, cols);
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < cols; ++c)
    {
      double v;
      in.read(reinterpret_cast<char*>(&v), sizeof v);
      m(r, c) = v;
    }
  }
  return static_cast<bool>(in);
}

struct Metric
{
  std::string name;
  MetricWeights weights;
};

struct Variant
{
  std::string name;
  bool automatic = false;
  int fixedK = 0;
  SpectralSegmentationTuning tuning;
  int maxParts = SpectralSegmentationParameters().maxParts;
};

Variant ParseVariant(const std::string& text)
{
  Variant v;
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
  {
    throw std::invalid_argument("variant needs NAME=SPEC: " + text);
  }
  v.name = text.substr(0, eq);
  const std::vector<std::string> items = Split(text.substr(eq + 1), ',');
  if (items.empty() || items[0] != "hier")
  {
    throw std::invalid_argument("variant SPEC starts with hier: " + text);
  }
  for (size_t i = 1; i < items.size(); ++i)
  {
    const size_t c = items[i].find(':');
    if (c == std::string::npos)
    {
      throw std::invalid_argument("KEY:VALUE expected: " + items[i]);
    }
    const std::string key = items[i].substr(0, c), value = items[i].substr(c + 1);
    const double x = std::stod(value);
    auto& t = v.tuning;
    if (key == "auto")
      v.automatic = x != 0;
    else if (key == "tau")
      t.autoThreshold = x;
    else if (key == "wall")
      t.autoWallStrength = x;
    else if (key == "over")
      t.overSegmentation = x;
    else if (key == "maxkm")
      t.maxKMeansClusters = static_cast<int>(x);
    else if (key == "lambda")
      t.metricStrength = x;
    else if (key == "b")
      t.lengthExponent = x;
    else if (key == "q")
      t.areaExponent = x;
    else if (key == "swaps")
      t.maxSwaps = static_cast<int>(x);
    else if (key == "margin")
      t.swapMargin = x;
    else if (key == "minsplit")
      t.minSplitAreaFraction = x;
    else if (key == "eps")
      t.refineEpsilon = x;
    else if (key == "mpa")
      t.minPartAreaFraction = x;
    else if (key == "refine")
      t.refineBoundaries = x != 0;
    else if (key == "snap")
      v.tuning.snapBand = std::stod(value);
    else if (key == "seeds")
      v.tuning.splitSeeds = std::stoi(value);
    else if (key == "k")
      v.fixedK = static_cast<int>(x);
    else if (key == "scores")
      t.recordMergeScores = x != 0;
    else if (key == "maxparts")
      v.maxParts = static_cast<int>(x);
    else if (key == "kmseed")
      t.seed = static_cast<unsigned>(x);
    else
      throw std::invalid_argument("unknown variant key " + key);
  }
  return v;
}

int CountParts(const std::vector<int>& labels)
{
  return static_cast<int>(std::set<int>(labels.begin(), labels.end()).size());
}

int Run(int argc, char* argv[])
{
  if (argc < 5)
  {
    std::fprintf(stderr, "usage: %s run PSB_DIR CACHE RESULTS [options]\n", argv[0]);
    return 2;
  }
  const std::string psb = argv[2], cache = argv[3], resultsPath = argv[4];
  std::vector<int> models;
  std::vector<Metric> metrics;
  std::vector<double> sigmas;
  std::vector<Variant> variants;
  int landmarks = SpectralSegmentationParameters().numberOfLandmarks;
  bool rowCache = true;
  bool embeddingCache = true;
  ReferencePointParameters referenceParameters;
  VolumetricShapeImageParameters vsiParameters;
  bool humans = false;
  bool noVariants = false;
  std::string labelsDir;
  for (int i = 5; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc)
        throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--models")
      for (const auto& m : Split(next(), ','))
        models.push_back(std::stoi(m));
    else if (a == "--metrics")
      for (const auto& m : Split(next(), ';'))
      {
        const size_t eq = m.find('=');
        const std::vector<std::string> w = Split(m.substr(eq + 1), ',');
        Metric metric;
        metric.name = m.substr(0, eq);
        metric.weights.geodesic = std::stod(w.at(0));
        metric.weights.angular = std::stod(w.at(1));
        metric.weights.vsi = std::stod(w.at(2));
        metric.weights.sdf = 0.0;
        const std::string invalid = metric.weights.Validate();
        if (!invalid.empty())
          throw std::invalid_argument(metric.name + ": " + invalid);
        metrics.push_back(metric);
      }
    else if (a == "--sigmas")
      for (const auto& s : Split(next(), ','))
        sigmas.push_back(std::stod(s));
    else if (a == "--variants")
    {
      const std::string spec = next();
      noVariants = spec == "none";
      if (!noVariants)
        for (const auto& v : Split(spec, ';'))
          variants.push_back(ParseVariant(v));
    }
    else if (a == "--landmarks")
      landmarks = std::stoi(next());
    else if (a == "--rays")
      referenceParameters.numberOfRays = std::stoi(next());
    else if (a == "--recentring")
      referenceParameters.recentringPasses = std::stoi(next());
    else if (a == "--vsi-subset")
      vsiParameters.subsetCellSize = std::stod(next());
    else if (a == "--no-row-cache")
      rowCache = false;
    else if (a == "--no-embedding-cache")
      embeddingCache = false;
    else if (a == "--humans")
      humans = true;
    else if (a == "--labels")
      labelsDir = next();
    else
      throw std::invalid_argument("unknown argument " + a);
  }
  if (metrics.empty())
    metrics.push_back({ "part-aware", MetricWeights() });
  if (sigmas.empty())
    sigmas.push_back(SpectralSegmentationTuning().sigmaScale);
  if (variants.empty() && !noVariants)
    variants.push_back(ParseVariant("lib=hier"));
  const std::vector<int> nseg = bench::ReadBenchmarkParts(psb);
  if (models.empty())
    models = bench::ListModels(psb);
  const std::set<std::pair<std::string, int>> done = bench::DoneResults(resultsPath);
  std::ofstream csv = bench::AppendResults(resultsPath);
  const std::string landmarkTag = landmarks == 200 ? "" : "-l" + std::to_string(landmarks);

  for (int model : models)
  {
    const std::string id = std::to_string(model);
    const int kHuman = nseg.at(model - 1);
    const auto name = [&](const Metric& m, double sigma, const Variant& v) {
      char s[32];
      std::snprintf(s, sizeof s, "%g", sigma);
      return m.name + landmarkTag + "/s" + s + "/" + v.name;
    };
    const bool humansNeeded = humans && !done.count({ "humans", model });
    bool metricsNeeded = false;
    for (const Metric& m : metrics)
      for (double sigma : sigmas)
        for (const Variant& v : variants)
          metricsNeeded = metricsNeeded || !done.count({ name(m, sigma, v), model });
    if (!humansNeeded && !metricsNeeded)
      continue;
    const TriangleMesh mesh = TriangulatePolygons(ReadOffFile(psb + "/off/" + id + ".off")).mesh;
    const std::vector<std::vector<int>> references =
      bench::ReadHumanSegmentations(psb, model, mesh.NumberOfFaces());
    if (humansNeeded)
    {
      const SegmentationScores s = bench::HumansLeaveOneOut(mesh, references);
      bench::WriteResultRow(
        csv, "humans", model, kHuman, static_cast<int>(references.size()), s, 0, 0);
      std::fprintf(stderr, "%-48s model %3d k %2d: %zu humans, leave-one-out RI %.4f\n",
        "humans", model, kHuman, references.size(), s.randIndexError);
    }
    if (!metricsNeeded)
      continue;
    const FaceGeometry geometry = ComputeFaceGeometry(mesh);
    const DualGraph graph = BuildDualGraph(mesh);

    // Edge weight terms and shape diameters (cached).
    EdgeWeightSet terms;
    Eigen::VectorXd diameters;
    {
      Eigen::MatrixXd t, d;
      const std::string path = cache + "/terms/" + id + ".bin";
      const std::string sdfPath = cache + "/sdf/" + id + ".bin";
      const bool haveTerms =
        ReadMatrix(path, t) && t.rows() == graph.NumberOfEdges() && t.cols() == 3;
      const bool haveSdf = ReadMatrix(sdfPath, d) && d.rows() == graph.numberOfFaces && d.cols() == 1;
      if (haveTerms)
      {
        terms.geodesic = t.col(0);
        terms.angular = t.col(1);
        terms.vsi = t.col(2);
      }
      if (haveSdf)
      {
        diameters = d.col(0);
      }
      if (!haveTerms || !haveSdf)
      {
        const auto caster = CreateRayCaster("embree", mesh);
        const ReferencePoints refs = ComputeReferencePoints(
          mesh, geometry, graph, *caster, referenceParameters);
        diameters = refs.diameters;
        WriteMatrix(sdfPath, Eigen::MatrixXd(diameters));
        if (!haveTerms)
        {
          terms = SurfaceEdgeWeights(mesh, geometry, graph);
          const VolumetricShapeImages vsi =
            ComputeVolumetricShapeImages(mesh, refs.points, *caster, vsiParameters);
          terms.vsi = NormalizeWeights(VsiWeights(vsi.reaches, graph, geometry.centroids));
          t.resize(graph.NumberOfEdges(), 3);
          t.col(0) = terms.geodesic;
          t.col(1) = terms.angular;
          t.col(2) = terms.vsi;
          WriteMatrix(path, t);
        }
      }
    }

    for (const Metric& metric : metrics)
    {
      bool metricNeeded = false;
      for (double sigma : sigmas)
        for (const Variant& v : variants)
          metricNeeded = metricNeeded || !done.count({ name(metric, sigma, v), model });
      if (!metricNeeded)
        continue;
      const Eigen::VectorXd w = BlendEdgeWeights(terms, metric.weights);
      const std::string metricDir = cache + "/" + metric.name + landmarkTag;
      LandmarkDistances ld;
      bool haveRows = false;
      const auto rows = [&]() -> const LandmarkDistances& {
        if (!haveRows)
        {
          const std::string path = metricDir + "/rows/" + id + ".bin";
          Eigen::MatrixXd d;
          if (rowCache && ReadMatrix(path, d) && d.cols() == graph.numberOfFaces + 1)
          {
            ld.landmarks.resize(d.rows());
            for (int l = 0; l < d.rows(); ++l)
              ld.landmarks[l] = static_cast<int>(d(l, 0));
            ld.distances = d.rightCols(graph.numberOfFaces);
          }
          else
          {
            ld = ComputeLandmarkDistances(graph, w, landmarks);
            if (rowCache)
            {
              d.resize(ld.distances.rows(), graph.numberOfFaces + 1);
              for (int l = 0; l < d.rows(); ++l)
                d(l, 0) = ld.landmarks[l];
              d.rightCols(graph.numberOfFaces) = ld.distances;
              WriteMatrix(path, d);
            }
          }
          haveRows = true;
        }
        return ld;
      };
      for (double sigma : sigmas)
      {
        bool sigmaNeeded = false;
        for (const Variant& v : variants)
          sigmaNeeded = sigmaNeeded || !done.count({ name(metric, sigma, v), model });
        if (!sigmaNeeded)
          continue;
        constexpr int kColumns = 45;
        SpectralEmbedding embedding;
        {
          char s[32];
          std::snprintf(s, sizeof s, "%g", sigma);
          const std::string path = metricDir + "/emb-s" + s + "/" + id + ".bin";
          Eigen::MatrixXd e;
          if (embeddingCache && ReadMatrix(path, e) && e.rows() == graph.numberOfFaces + 1)
          {
            embedding.eigenvalues = e.row(0).transpose();
            embedding.vectors = e.bottomRows(graph.numberOfFaces);
            embedding.exact = false;
          }
          else
          {
            embedding = ComputeSpectralEmbedding(rows(), sigma, kColumns);
            if (embeddingCache)
            {
              e.resize(graph.numberOfFaces + 1, embedding.vectors.cols());
              e.row(0) = embedding.eigenvalues.transpose();
              e.bottomRows(graph.numberOfFaces) = embedding.vectors;
              WriteMatrix(path, e);
            }
          }
        }
        for (const Variant& v : variants)
        {
          const std::string config = name(metric, sigma, v);
          if (done.count({ config, model }))
            continue;
          SpectralSegmentationTuning tuning = v.tuning;
          tuning.sigmaScale = sigma;
          const int k =
            v.automatic ? 0 : (v.fixedK > 0 ? std::min(v.fixedK, graph.numberOfFaces) : kHuman);
          const double t0 = Now();
          const std::clock_t c0 = std::clock();
          const PartHierarchyResult hr =
            SegmentSpectralEmbedding(graph, geometry, w, embedding, k, v.maxParts, tuning, 0, diameters);
          const std::vector<int>& labels = hr.labels;
          const double seconds = Now() - t0;
          const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
          if (!hr.mergeScores.empty())
          {
            // one line CONFIG,MODEL,COUNT:VALUE,... per run
            const auto append = [&](const std::string& suffix,
                                  const std::vector<std::pair<int, double>>& values) {
              std::ofstream out(resultsPath + suffix, std::ios::app);
              out << config << ',' << model;
              for (const auto& [c, x] : values)
                out << ',' << c << ':' << x;
              out << '\n';
            };
            append(".scores", hr.mergeScores);
            append(".walls", hr.wallStrengths);
          }
          if (!labelsDir.empty())
          {
            std::string leaf = config;
            std::replace(leaf.begin(), leaf.end(), '/', '+');
            const std::string dir = labelsDir + "/" + leaf;
            std::filesystem::create_directories(dir);
            WriteSegFile(dir + "/" + id + ".seg", labels);
          }
          const SegmentationScores s = EvaluateAgainstReferences(mesh, labels, references);
          const int parts = CountParts(labels);
          bench::WriteResultRow(csv, config, model, kHuman, parts, s, seconds, cpu);
          std::fprintf(stderr, "%-48s model %3d k %2d parts %3d RI %.4f %.3f s (CPU %.3f s)\n",
            config.c_str(), model, kHuman, parts, s.randIndexError, seconds, cpu);
        }
      }
    }
  }
  return 0;
}

struct Mean
{
  double ri = 0, cd = 0, hd = 0, gce = 0, lce = 0, sec = 0;
  int n = 0, ncd = 0;
  void Add(const ResultRow& r)
  {
    ri += r.ri;
    hd += r.hd;
    gce += r.gce;
    lce += r.lce;
    sec += r.seconds;
    if (std::isfinite(r.cd))
    {
      cd += r.cd;
      ++ncd;
    }
    ++n;
  }
  double RI() const { return n ? ri / n : NAN; }
};

int Report(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s report RESULTS --family NAME=REGEX ...\n", argv[0]);
    return 2;
  }
  const std::vector<ResultRow> rows = ReadResults(argv[2]);
  std::vector<std::pair<std::string, std::regex>> families;
  std::vector<std::string> familyText;
  std::string baseline;
  std::vector<std::string> autoHist;
  std::vector<std::string> compare;
  bool perCategory = true;
  bool grid = false;
  for (int i = 3; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--family" && i + 1 < argc)
    {
      const std::string f = argv[++i];
      const size_t eq = f.find('=');
      families.emplace_back(f.substr(0, eq), std::regex(f.substr(eq + 1)));
      familyText.push_back(f.substr(eq + 1));
    }
    else if (a == "--baseline" && i + 1 < argc)
      baseline = argv[++i];
    else if (a == "--auto-hist" && i + 1 < argc)
      autoHist.push_back(argv[++i]);
    else if (a == "--compare" && i + 1 < argc)
      compare = Split(argv[++i], ',');
    else if (a == "--no-categories")
      perCategory = false;
    else if (a == "--grid")
      grid = true;
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  // config -> model -> row (the last row wins)
  std::map<std::string, std::map<int, ResultRow>> byConfig;
  std::set<int> allModels;
  for (const ResultRow& r : rows)
  {
    byConfig[r.config][r.model] = r;
    if (r.config != "humans")
      allModels.insert(r.model);
  }
  const auto complete = [&](const std::string& c) {
    return byConfig.count(c) && byConfig.at(c).size() == allModels.size();
  };
  // set < 0: every model, else the models of PsbSplitSets()[set]
  const auto& sets = bench::PsbSplitSets();
  const auto mean = [&](const std::string& c, int set) {
    Mean m;
    for (const auto& [model, r] : byConfig.at(c))
      if (allModels.count(model) && (set < 0 || sets[set].Contains(model)))
        m.Add(r);
    return m;
  };
  const bool haveHumans = byConfig.count("humans") > 0;
  // "| all | set 1 | ... |" cells of one configuration: RI and the number of models
  const auto setCells = [&](const std::string& c) {
    std::string cells;
    char buf[64];
    for (int set = -1; set < static_cast<int>(sets.size()); ++set)
    {
      const Mean m = mean(c, set);
      std::snprintf(buf, sizeof buf, " %.4f (%d) |", m.RI(), m.n);
      cells += buf;
    }
    return cells;
  };
  std::string setHeader = "| all |", setRule = "|---|";
  for (const auto& set : sets)
  {
    setHeader += " " + set.name + " |";
    setRule += "---|";
  }
  std::vector<std::string> categories;
  for (int model : allModels)
    if (std::find(categories.begin(), categories.end(), Category(model)) == categories.end())
      categories.push_back(Category(model));
  const auto categoryMean = [&](const std::string& c, const std::string& cat) {
    Mean m;
    for (const auto& [model, r] : byConfig.at(c))
      if (Category(model) == cat)
        m.Add(r);
    return m;
  };
  std::map<std::string, std::string> chosenAll;
  std::printf("%zu models, %zu configurations in %s\n", allModels.size(), byConfig.size(), argv[2]);
  for (size_t fi = 0; fi < families.size(); ++fi)
  {
    const auto& [fname, re] = families[fi];
    std::vector<std::string> members;
    for (const auto& [c, m] : byConfig)
      if (std::regex_search(c, re) && complete(c))
        members.push_back(c);
    std::printf("\n## family %s (`%s`): grid of %zu complete configurations\n\n", fname.c_str(),
      familyText[fi].c_str(), members.size());
    if (members.empty())
      continue;
    // chosen[0]: on every model; chosen[set + 1]: on PsbSplitSets()[set]
    std::vector<std::string> chosen(sets.size() + 1);
    std::vector<double> best(sets.size() + 1, 1e9);
    for (const std::string& c : members)
      for (int set = -1; set < static_cast<int>(sets.size()); ++set)
      {
        const double ri = mean(c, set).RI();
        if (ri < best[set + 1])
        {
          best[set + 1] = ri;
          chosen[set + 1] = c;
        }
      }
    std::printf("| chosen on | configuration | RI there | scored on | RI there | RI on all |\n"
                "|---|---|---|---|---|---|\n");
    for (const auto& [tune, score] : bench::PsbSplitDirections())
      std::printf("| %s | %s | %.4f | %s | **%.4f** | %.4f |\n", sets[tune].name.c_str(),
        chosen[tune + 1].c_str(), best[tune + 1], sets[score].name.c_str(),
        mean(chosen[tune + 1], score).RI(), mean(chosen[tune + 1], -1).RI());
    std::printf("| all | %s | %.4f | – | – | %.4f |\n", chosen[0].c_str(), best[0], best[0]);
    std::printf("\n%s on every set of positions:\n\n| configuration %s\n|---%s\n| %s |%s\n",
      chosen[0].c_str(), setHeader.c_str(), setRule.c_str(), chosen[0].c_str(),
      setCells(chosen[0]).c_str());
    if (haveHumans)
      std::printf("| humans, leave one out |%s\n", setCells("humans").c_str());
    if (grid)
    {
      std::printf("\nevery configuration of the family:\n\n| configuration %s\n|---%s\n",
        setHeader.c_str(), setRule.c_str());
      for (const std::string& c : members)
        std::printf("| %s |%s\n", c.c_str(), setCells(c).c_str());
    }
    chosenAll[fname] = chosen[0];
    if (perCategory)
    {
      const std::string& c = chosen[0];
      std::printf("\n%s, per category:\n\n| category | models | RI | CD | HD | GCE | LCE | s | parts=k |\n"
                  "|---|---|---|---|---|---|---|---|---|\n", c.c_str());
      Mean all;
      int exact = 0;
      for (const std::string& cat : categories)
      {
        const Mean m = categoryMean(c, cat);
        int ex = 0;
        for (const auto& [model, r] : byConfig.at(c))
          if (Category(model) == cat)
            ex += r.parts == r.k ? 1 : 0;
        exact += ex;
        std::printf("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %d |\n", cat.c_str(), m.n,
          m.RI(), m.ncd ? m.cd / m.ncd : NAN, m.hd / m.n, m.gce / m.n, m.lce / m.n, m.sec / m.n, ex);
      }
      for (const auto& [model, r] : byConfig.at(c))
        all.Add(r);
      std::printf("| **all** | %d | **%.4f** | %.3f | %.3f | %.3f | %.3f | %.3f | %d |\n", all.n,
        all.RI(), all.ncd ? all.cd / all.ncd : NAN, all.hd / all.n, all.gce / all.n,
        all.lce / all.n, all.sec / all.n, exact);
    }
    if (!baseline.empty() && complete(baseline))
    {
      int wins = 0, losses = 0;
      for (const std::string& cat : categories)
      {
        const double a = categoryMean(chosen[0], cat).RI(), b = categoryMean(baseline, cat).RI();
        wins += a < b - 1e-9 ? 1 : 0;
        losses += a > b + 1e-9 ? 1 : 0;
      }
      std::printf("\nagainst %s (RI %.4f): lower RI in %d, higher in %d of %zu categories\n",
        baseline.c_str(), mean(baseline, -1).RI(), wins, losses, categories.size());
    }
  }
  if (compare.size() == 2 && chosenAll.count(compare[0]) && chosenAll.count(compare[1]))
  {
    const std::string a = chosenAll[compare[0]], b = chosenAll[compare[1]];
    std::printf("\n## per category: %s (%s) against %s (%s)\n\n| category | %s | %s | margin | ahead |\n|---|---|---|---|---|\n",
      compare[0].c_str(), a.c_str(), compare[1].c_str(), b.c_str(), compare[0].c_str(),
      compare[1].c_str());
    int wa = 0, wb = 0;
    for (const std::string& cat : categories)
    {
      const double x = categoryMean(a, cat).RI(), y = categoryMean(b, cat).RI();
      const char* ahead = x < y - 1e-9 ? compare[0].c_str() : (y < x - 1e-9 ? compare[1].c_str() : "tie");
      wa += x < y - 1e-9;
      wb += y < x - 1e-9;
      std::printf("| %s | %.3f | %.3f | %+.3f | %s |\n", cat.c_str(), x, y, y - x, ahead);
    }
    std::printf("| **all** | **%.4f** | **%.4f** | %+.4f | %s %d, %s %d |\n", mean(a, -1).RI(),
      mean(b, -1).RI(), mean(b, -1).RI() - mean(a, -1).RI(), compare[0].c_str(), wa,
      compare[1].c_str(), wb);
  }
  for (const std::string& c : autoHist)
  {
    if (!complete(c))
    {
      std::printf("\n%s: incomplete\n", c.c_str());
      continue;
    }
    std::map<int, int> hist;
    double absSum = 0;
    for (const auto& [model, r] : byConfig.at(c))
    {
      ++hist[r.parts - r.k];
      absSum += std::abs(r.parts - r.k);
    }
    std::printf("\n%s: RI %.4f, mean |parts - k| %.2f; histogram of parts - k:\n\n| parts - k |",
      c.c_str(), mean(c, -1).RI(), absSum / byConfig.at(c).size());
    for (const auto& [d, n] : hist)
      std::printf(" %+d |", d);
    std::printf("\n|---|");
    for (size_t i = 0; i < hist.size(); ++i)
      std::printf("---|");
    std::printf("\n| meshes |");
    for (const auto& [d, n] : hist)
      std::printf(" %d |", n);
    std::printf("\n");
  }
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  try
  {
    if (argc >= 2 && std::string(argv[1]) == "run")
      return Run(argc, argv);
    if (argc >= 2 && std::string(argv[1]) == "report")
      return Report(argc, argv);
    std::fprintf(stderr, "usage: %s run PSB_DIR CACHE RESULTS [options] | report RESULTS [options]\n",
      argv[0]);
    return 2;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "BenchSegmentationCuts: %s\n", e.what());
    return 1;
  }
}
