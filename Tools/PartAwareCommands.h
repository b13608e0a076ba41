// The subcommands of the `partaware` tool and their shared option parsing.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;

namespace partaware
{
namespace tool
{

/// A usage error: printed with the command's help hint, exit code 2.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Parsed command line of one subcommand: positional arguments and --name value options.
class Arguments
{
public:
  /// `valued` are the options that take a value, `flags` the ones that do not.
  Arguments(int argc, char** argv, int first, const std::set<std::string>& valued,
    const std::set<std::string>& flags);

  const std::vector<std::string>& Positional() const { return this->Free; }
  bool Has(const std::string& name) const;
  std::string Get(const std::string& name, const std::string& fallback = "") const;
  double GetDouble(const std::string& name, double fallback, double lo, double hi) const;
  int GetInt(const std::string& name, int fallback, int lo, int hi) const;
  std::vector<int> GetIntList(const std::string& name) const;

private:
  std::vector<std::string> Free;
  std::map<std::string, std::string> Values;
  std::set<std::string> Flags;
};

/// Observes ProgressEvent / ErrorEvent / WarningEvent of the algorithms of a pipeline: prints a
/// progress line on stderr (unless --quiet) and collects errors so that a command can fail with
/// their text and a non-zero exit.
class PipelineMonitor
{
public:
  explicit PipelineMonitor(bool quiet);
  ~PipelineMonitor();
  void Watch(vtkAlgorithm* algorithm, const std::string& stage);
  /// Throws std::runtime_error with the collected errors, if any.
  void ThrowIfFailed() const;
  void EndLine();

  struct State;

private:
  State* S;
};

int Main(int argc, char** argv);

// the subcommands (PartAwareCommands*.cxx)
int CommandInfo(int argc, char** argv);
int CommandDistance(int argc, char** argv);
int CommandReferencePoints(int argc, char** argv);
int CommandSegment(int argc, char** argv);
int CommandEvaluate(int argc, char** argv);
int CommandRender(int argc, char** argv);
int CommandSample(int argc, char** argv);
int CommandRetrieve(int argc, char** argv);
int CommandRegister(int argc, char** argv);

} // namespace tool
} // namespace partaware
