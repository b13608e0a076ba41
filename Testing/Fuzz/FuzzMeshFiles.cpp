// libFuzzer target for the checks that run before VTK parses a mesh file
// (vtkPartAwareMeshReader): partaware::CheckPly (PLY header, counts against the size, lists,
// indices), partaware::ParseStl (binary size against the triangle count, ASCII syntax) and
// partaware::CheckObj (text, numbers, index ranges). Every input goes through all three.
//
// Contract checked on every input (a violation aborts, so libFuzzer reports it):
// - each returns or throws std::runtime_error whose message starts with the file's name;
//   nothing else (no other exception, no crash, no undefined behaviour);
// - CheckPly: an accepted file's counts fit in its bytes (a binary vertex takes at least one
//   byte, a face at least 1 + 3 bytes; an ASCII record at least 2);
// - ParseStl: an accepted mesh has 3 vertices per face, every index in range, finite
//   coordinates; it is a binary file of exactly 84 + 50 n bytes for n triangles, or text that
//   starts with 'solid';
// - CheckObj: an accepted file has no more faces than lines.
#include "ObjIO.h"
#include "PlyCheck.h"
#include "StlIO.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

extern "C" const char* __ubsan_default_options()
{
  return "halt_on_error=1:print_stacktrace=1";
}

namespace
{
const std::string kName = "fuzz";

void Check(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "FuzzMeshFiles: contract violated: %s\n", what);
    std::abort();
  }
}

template <typename Work>
void Guarded(Work work, const char* what)
{
  try
  {
    work();
  }
  catch (const std::runtime_error& e)
  {
    Check(std::string_view(e.what()).substr(0, kName.size()) == kName, what);
  }
  catch (...)
  {
    Check(false, what);
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  Guarded(
    [&] {
      const partaware::PlySummary s = partaware::CheckPly(bytes, kName);
      const long long least = s.binary ? s.vertices + 4 * s.faces : 2 * (s.vertices + s.faces);
      Check(s.vertices >= 0 && s.faces >= 0 && least <= static_cast<long long>(size),
        "CheckPly accepted counts that do not fit in the file");
    },
    "CheckPly: an error other than 'fuzz: ...'");
  Guarded(
    [&] {
      const partaware::TriangleMesh m = partaware::ParseStl(bytes, kName);
      Check(m.NumberOfVertices() == 3 * m.NumberOfFaces(), "ParseStl: not 3 vertices per face");
      Check(m.NumberOfFaces() > 0, "ParseStl accepted a file without triangles");
      Check(m.vertices.allFinite(), "ParseStl accepted a non-finite coordinate");
      Check(m.faces.minCoeff() >= 0 && m.faces.maxCoeff() < m.NumberOfVertices(),
        "ParseStl: an index out of range");
      const bool binarySize = size == 84 + 50 * static_cast<std::size_t>(m.NumberOfFaces());
      const std::size_t first = bytes.find_first_not_of(" \t\r\n");
      std::string keyword(bytes.substr(first == std::string_view::npos ? 0 : first, 5));
      for (char& c : keyword)
        c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
      Check(binarySize || keyword == "solid",
        "ParseStl accepted a file that is neither a complete binary STL nor 'solid ...'");
    },
    "ParseStl: an error other than 'fuzz: ...'");
  Guarded(
    [&] {
      const partaware::ObjSummary s = partaware::CheckObj(bytes, kName);
      std::size_t lines = 1;
      for (const char c : bytes)
        lines += c == '\n';
      Check(s.faces >= 0 && static_cast<std::size_t>(s.faces) <= lines,
        "CheckObj counted more faces than lines");
    },
    "CheckObj: an error other than 'fuzz: ...'");
  return 0;
}
