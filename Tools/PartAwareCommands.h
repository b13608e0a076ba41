// The subcommands of the `partaware` tool and the progress/error monitor they share.
#pragma once

#include "PartAwareOptions.h"

#include <string>
#include <vector>

class vtkAlgorithm;

namespace partaware
{
namespace tool
{

/// Observes ProgressEvent / ErrorEvent / WarningEvent of the algorithms of a pipeline: prints a
/// progress line on stderr (unless --quiet) and collects errors so that a command can fail with
/// their text and a non-zero exit.
class PipelineMonitor
{
public:
  explicit PipelineMonitor(bool quiet);
  ~PipelineMonitor();
  void Watch(vtkAlgorithm* algorithm, const std::string& stage);
  /// Watches `algorithm`, updates it and throws (std::runtime_error) with the errors of the
  /// pipeline, if any.
  void Run(vtkAlgorithm* algorithm, const std::string& stage);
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
