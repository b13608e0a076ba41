// Mesh files for the command-line tool and the examples: reader and writer chosen by extension;
// every file is written completely or not at all (partaware::WriteFileAtomically).
#pragma once

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace partaware
{
namespace tool
{

/// Reads .off (vtkPartAwareOFFReader), .ply, .obj, .stl, .vtp, .vtk (legacy polydata).
/// Throws std::runtime_error with a readable message (unknown extension, missing file, reader
/// error, empty mesh).
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

/// Writes .vtp, .vtk, .ply, .stl or .off (WriteFileAtomically). Refuses (std::runtime_error) to
/// overwrite `protectedPath` (the input) and to write into a missing folder.
void WriteMesh(vtkPolyData* mesh, const std::string& path, const std::string& protectedPath = "");

/// The text of a VTK error or warning event without VTK's "ERROR: In /path/file.cxx, line N\n
/// vtkClass (0x...): " prefix and trailing newlines.
std::string VtkMessageText(const char* message);

/// Lower-case extension without the dot ("" when none).
std::string Extension(const std::string& path);

/// Throws when `path` cannot be created (its folder is missing) or is the same file as
/// `protectedPath`. Called before any long computation so bad output paths fail fast.
void CheckOutputPath(const std::string& path, const std::string& protectedPath = "");

} // namespace tool
} // namespace partaware
