// Files of the command-line tool: meshes read by vtkPartAwareMeshReader, and the outputs of a
// command, declared before any work and written together (partaware::OutputFiles).
#pragma once

#include "AtomicFile.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

class vtkImageData;
class vtkPolyData;

namespace partaware
{
namespace tool
{

class Options;
struct RenderOptions;
struct RenderPanel;

/// Reads .off .ply .obj .stl .vtp .vtk with vtkPartAwareMeshReader (checked before parsing;
/// coincident points merged unless `mergePoints` is false; `mergedPoints` receives how many).
/// Throws std::runtime_error with the reader's message (unknown extension, missing file,
/// truncated or garbled file, no cells).
vtkSmartPointer<vtkPolyData> ReadMesh(
  const std::string& path, bool mergePoints = true, vtkIdType* mergedPoints = nullptr);

/// ReadMesh with the command's --no-merge-points; says on stderr how many points were merged
/// (unless --quiet).
vtkSmartPointer<vtkPolyData> ReadInputMesh(const Options& options, const std::string& path);

/// Lower-case extension without the dot ("" when none).
std::string Extension(const std::string& path);

/// The mesh formats the tool writes, by extension.
const std::vector<std::string>& MeshOutputFormats();

/// The bytes of a mesh file of the format `extension` (MeshOutputFormats()): .vtp (inline
/// binary, so that ParaView 5.11 with Debian 12's current expat opens it; LZ4-compressed) and
/// .vtk (legacy binary) keep every array; .ply .stl .obj .off hold the geometry as
/// triangles. Throws std::runtime_error naming `path`.
std::string MeshFileBytes(vtkPolyData* mesh, const std::string& extension, const std::string& path);

/// What an output of a command holds; its file name's extension picks the format.
enum class OutputType
{
  Mesh,   ///< .vtp .vtk .ply .stl .obj .off
  Labels, ///< a .seg file (any name; "-" = standard output)
  Picture ///< .png
};

/// The output files of one command: every one is declared (and checked) before any work,
/// staged when it is computed, and all are committed together at the end, or none
/// (partaware::OutputFiles: symbolic links written through, FIFOs and devices streamed, the
/// inputs never overwritten, SIGINT/SIGTERM leave no temporary behind).
class CommandOutputs
{
public:
  /// `inputs`: the command's input files, which no output may overwrite.
  CommandOutputs(const Options& options, std::vector<std::string> inputs);
  /// The same, then Declare(flag, type) for each of `declared` in order.
  CommandOutputs(const Options& options, std::vector<std::string> inputs,
    const std::vector<std::pair<std::string, OutputType>>& declared);

  /// Declares the file of option `flag` (e.g. "out") when the command line gives it: checks
  /// its extension against `type` (UsageError for a picture that is not .png,
  /// std::runtime_error for an unknown mesh format) and the path (OutputFiles::Declare); for a
  /// picture also the X display (RequireXDisplay).
  void Declare(const std::string& flag, OutputType type);
  /// True when `flag` was declared (given on the command line).
  bool Has(const std::string& flag) const;

  /// Stages the mesh of `flag`. Without --all-arrays only `resultArrays` (cell, point and
  /// field data of those names) stay, for the commands that pass them; an empty list keeps
  /// every array.
  void SetMesh(const std::string& flag, vtkPolyData* mesh,
    const std::vector<std::string>& resultArrays = {});
  void SetLabels(const std::string& flag, const std::vector<int>& labels);
  void SetPicture(const std::string& flag, const std::vector<RenderPanel>& panels,
    const RenderOptions& render);

  /// Writes every staged output together, then "wrote: PATH" for each on Report().
  void Commit();

  /// Where the command's report goes: standard output, or standard error when an output is
  /// written to standard output.
  std::ostream& Report() const;

private:
  struct Declared
  {
    std::string flag, path;
    OutputType type;
  };
  const Declared* Find(const std::string& flag) const;

  const Options& Given;
  OutputFiles Files;
  std::vector<Declared> Outputs;
  bool AllArrays = false;
};

} // namespace tool
} // namespace partaware
