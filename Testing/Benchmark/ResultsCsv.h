// The results CSV of the segmentation benchmarks that score on the PSB subset one row at a time
// (BenchSegmentationCuts run, BenchShapeDiameter --psb; BenchSegmentationCuts report reads it):
//
//   config,model,k,parts,ri,cd,hd,gce,lce,seconds,cpu
//
// one row per configuration and model: k the benchmark's (ReadBenchmarkParts), parts the
// candidate's segment count, the five scores of EvaluateAgainstReferences (RI error, CD or
// "nan", HD, GCE, LCE), the wall and CPU seconds of the segmentation. Runs append to an existing
// file and skip the (config, model) pairs it already holds, so a run can be resumed and a grid
// can grow over several runs; every row is flushed as it is written.
#pragma once

#include "SegmentationEvaluation.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace partaware
{
namespace bench
{

/// The non-empty items of s between separators.
inline std::vector<std::string> Split(const std::string& s, char sep)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
  {
    if (!item.empty())
    {
      out.push_back(item);
    }
  }
  return out;
}

/// One row of the results CSV.
struct ResultRow
{
  std::string config;
  int model = 0;
  int k = 0;
  int parts = 0;
  double ri = 0, cd = NAN, hd = 0, gce = 0, lce = 0, seconds = 0;
};

/// The rows of the results CSV at path, in file order (none when there is no file; the header
/// and lines of fewer than ten fields are passed over).
inline std::vector<ResultRow> ReadResults(const std::string& path)
{
  std::vector<ResultRow> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line.rfind("config,", 0) == 0)
    {
      continue;
    }
    const std::vector<std::string> f = Split(line, ',');
    if (f.size() < 10)
    {
      continue;
    }
    ResultRow r;
    r.config = f[0];
    r.model = std::stoi(f[1]);
    r.k = std::stoi(f[2]);
    r.parts = std::stoi(f[3]);
    r.ri = std::stod(f[4]);
    r.cd = f[5] == "nan" ? NAN : std::stod(f[5]);
    r.hd = std::stod(f[6]);
    r.gce = std::stod(f[7]);
    r.lce = std::stod(f[8]);
    r.seconds = std::stod(f[9]);
    rows.push_back(r);
  }
  return rows;
}

/// The (config, model) pairs the results CSV at path already holds.
inline std::set<std::pair<std::string, int>> DoneResults(const std::string& path)
{
  std::set<std::pair<std::string, int>> done;
  for (const ResultRow& r : ReadResults(path))
  {
    done.insert({ r.config, r.model });
  }
  return done;
}

/// Opens the results CSV at path for appending; a new file starts with the header line.
inline std::ofstream AppendResults(const std::string& path)
{
  const bool fresh = !std::filesystem::exists(path);
  std::ofstream csv(path, std::ios::app);
  if (fresh)
  {
    csv << "config,model,k,parts,ri,cd,hd,gce,lce,seconds,cpu\n";
  }
  csv.precision(6);
  return csv;
}

/// Writes and flushes one row.
inline void WriteResultRow(std::ostream& csv, const std::string& config, int model, int k,
  int parts, const SegmentationScores& s, double seconds, double cpu)
{
  csv << config << "," << model << "," << k << "," << parts << "," << s.randIndexError << ","
      << (s.hasCutDiscrepancy ? s.cutDiscrepancy : NAN) << "," << s.hammingDistance << ","
      << s.globalConsistencyError << "," << s.localConsistencyError << "," << seconds << ","
      << cpu << "\n";
  csv.flush();
}

} // namespace bench
} // namespace partaware
