// OFF reading/writing (OffIO.h): round trips, tolerated syntax, one readable error per kind of
// malformed input, fan triangulation, robustness against truncated and mutated files, and every
// PSB mesh.
#include "MeshCheck.h"
#include "OffIO.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

using namespace partaware;
namespace fs = std::filesystem;

namespace
{

/// A fresh folder under the system temp dir, removed at the end of the test.
class TempFolder
{
public:
  TempFolder()
  {
    static int counter = 0;
    this->Path = fs::temp_directory_path() /
      ("partaware-offio-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(this->Path);
  }
  ~TempFolder()
  {
    std::error_code ec;
    fs::remove_all(this->Path, ec);
  }
  fs::path Path;
};

int CountEntries(const fs::path& folder)
{
  int n = 0;
  for (auto it = fs::directory_iterator(folder); it != fs::directory_iterator(); ++it)
  {
    ++n;
  }
  return n;
}

/// The message of the runtime_error ParseOff throws, or "" when it parses.
std::string ParseError(const std::string& text)
{
  try
  {
    ParseOff(text, "in.off");
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return std::string();
}

const char* const kCubeQuads = "OFF\n"
                               "8 6 12\n"
                               "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                               "0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                               "4 0 3 2 1\n" // bottom, normal -z
                               "4 4 5 6 7\n" // top, +z
                               "4 0 1 5 4\n" // front, -y
                               "4 2 3 7 6\n" // back, +y
                               "4 1 2 6 5\n" // right, +x
                               "4 0 4 7 3\n"; // left, -x

} // namespace

TEST(OffIO, RoundTripIsExact)
{
  TriangleMesh m = partaware::test::MakeIcosphere(2, 0.7);
  m.vertices(0, 0) = 1.0 / 3.0; // a value that needs all 17 digits
  m.vertices(1, 1) = -1e-300;
  m.vertices(2, 2) = 12345678.9;
  TempFolder tmp;
  const std::string path = (tmp.Path / "ico.off").string();
  WriteOffFile(path, m);
  EXPECT_EQ(CountEntries(tmp.Path), 1) << "the temporary file must be gone after the rename";

  const OffMesh off = ReadOffFile(path);
  EXPECT_TRUE(off.warnings.empty());
  ASSERT_EQ(off.vertices.rows(), m.vertices.rows());
  EXPECT_TRUE((off.vertices.array() == m.vertices.array()).all()) << "shortest round-trip digits";
  ASSERT_EQ(off.polygons.size(), static_cast<std::size_t>(m.NumberOfFaces()));
  for (int f = 0; f < m.NumberOfFaces(); ++f)
  {
    ASSERT_EQ(off.polygons[f], (std::vector<int>{ m.faces(f, 0), m.faces(f, 1), m.faces(f, 2) }));
  }
  const Triangulation t = TriangulatePolygons(off);
  EXPECT_EQ(t.splitPolygons, 0);
  EXPECT_TRUE((t.mesh.faces.array() == m.faces.array()).all());
}

TEST(OffIO, WriteReplacesAnExistingFileAndRejectsBadMeshes)
{
  TempFolder tmp;
  const std::string path = (tmp.Path / "m.off").string();
  {
    std::ofstream old(path);
    old << "old content that is not OFF";
  }
  TriangleMesh m = partaware::test::MakeIcosphere(0);
  WriteOffFile(path, m);
  EXPECT_EQ(ReadOffFile(path).polygons.size(), 20u);
  EXPECT_EQ(CountEntries(tmp.Path), 1);

  TriangleMesh bad = m;
  bad.faces(3, 1) = 12; // 12 vertices: index 12 is out of range
  EXPECT_THROW(WriteOffFile(path, bad), std::invalid_argument);
  bad = m;
  bad.vertices(5, 2) = std::nan("");
  EXPECT_THROW(WriteOffFile(path, bad), std::invalid_argument);
  EXPECT_EQ(ReadOffFile(path).polygons.size(), 20u) << "a rejected write leaves the old file";

  try
  {
    WriteOffFile((tmp.Path / "no-such-folder" / "m.off").string(), m);
    FAIL() << "writing into a missing folder must throw";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
  EXPECT_EQ(CountEntries(tmp.Path), 1);
}

TEST(OffIO, CommentsBlankLinesCrLfAndCountsOnTheHeaderLine)
{
  const std::string text = "# a comment before the header\n"
                           "\n"
                           "OFF 4 2 0   # counts on the header line\r\n"
                           "   \t\n"
                           "# vertices\n"
                           "0 0 0\r\n"
                           "1 0 0 # trailing comment\n"
                           "\n"
                           "+1 1.5e0 0\n"
                           "0 1e-400 -0.0\n" // underflows to 0
                           "# faces\n"
                           "3 0 1 2\n"
                           "#\n"
                           "3 0 2 3\n"
                           "# trailing comment without newline";
  const OffMesh off = ParseOff("\xEF\xBB\xBF" + text, "c.off"); // with a byte-order mark
  EXPECT_TRUE(off.warnings.empty());
  ASSERT_EQ(off.vertices.rows(), 4);
  EXPECT_EQ(off.vertices(2, 0), 1.0);
  EXPECT_EQ(off.vertices(2, 1), 1.5);
  EXPECT_EQ(off.vertices(3, 1), 0.0);
  ASSERT_EQ(off.polygons.size(), 2u);
  EXPECT_EQ(off.polygons[1], (std::vector<int>{ 0, 2, 3 }));

  std::istringstream stream(text);
  EXPECT_EQ(ReadOff(stream, "s").polygons.size(), 2u);
}

TEST(OffIO, HeaderVariantsAndWarnings)
{
  // COFF: colours after x y z are expected, so no warning; face colours give one warning
  OffMesh off = ParseOff("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
                         "3 0 1 2 0.5 0.5 0.5\n");
  ASSERT_EQ(off.vertices.rows(), 3);
  EXPECT_EQ(off.vertices(1, 0), 1.0);
  ASSERT_EQ(off.warnings.size(), 1u);
  EXPECT_NE(off.warnings[0].find("face lines"), std::string::npos);

  off = ParseOff("NOFF\n3 1\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  EXPECT_TRUE(off.warnings.empty()); // the edge count is optional
  EXPECT_EQ(off.polygons.size(), 1u);

  // plain OFF with extra vertex values: tolerated with a warning
  off = ParseOff("OFF\n3 1 0\n0 0 0 7\n1 0 0 7\n0 1 0\n3 0 1 2\n");
  ASSERT_EQ(off.warnings.size(), 1u);
  EXPECT_NE(off.warnings[0].find("2 vertex lines"), std::string::npos) << off.warnings[0];

  // header glued to the first count (ModelNet)
  off = ParseOff("OFF3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ASSERT_EQ(off.warnings.size(), 1u);
  EXPECT_EQ(off.vertices.rows(), 3);

  // an empty mesh is a valid file
  off = ParseOff("OFF\n0 0 0\n");
  EXPECT_EQ(off.vertices.rows(), 0);
  EXPECT_TRUE(off.polygons.empty());
}

TEST(OffIO, MalformedInputGivesFileLineAndReason)
{
  struct Case
  {
    const char* what;
    std::string text;
    const char* expected; // prefix "in.off:<line>: " + a part of the reason
  };
  const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
  const std::vector<Case> cases = {
    { "empty file", "", "in.off:0: empty file" },
    { "only comments", "# nothing\n\n", "in.off:2: empty file" },
    { "missing header", "3 1 0\n" + tri + "3 0 1 2\n", "in.off:1: missing OFF header" },
    { "wrong header", "PLY\n3 1 0\n", "in.off:1: missing OFF header" },
    { "wrong header suffix", "OFFX\n3 1 0\n", "in.off:1: unknown header" },
    { "unknown prefix", "XOFF\n3 1 0\n", "in.off:1: unknown header" },
    { "4-D header", "4OFF\n3 1 0\n", "in.off:1: unsupported header" },
    { "binary", "OFF BINARY\n", "in.off:1: binary OFF is not supported" },
    { "no counts", "OFF\n# only a comment\n", "in.off:2: unexpected end of file: missing" },
    { "missing face count", "OFF\n3\n" + tri, "in.off:2: missing face count" },
    { "too many counts", "OFF\n3 1 0 9\n" + tri, "in.off:2: too many values" },
    { "non-integer count", "OFF\n3 1.5 0\n" + tri, "in.off:2: the face count '1.5' is not" },
    { "negative count", "OFF\n-3 1 0\n" + tri, "in.off:2: negative vertex count -3" },
    { "count beyond int", "OFF\n3 99999999999 0\n", "in.off:2: the face count 99999999999 is too" },
    { "huge counts", "OFF\n2000000000 2000000000 0\n0 0 0\n",
      "in.off:2: the header declares 2000000000 vertices and 2000000000 faces, which cannot fit" },
    { "truncated in vertices", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "in.off:2: the header declares" },
    { "truncated vertex list (fits bytes)", "OFF\n3 1 0\n0 0 0 # a long comment here\n1 0 0\n",
      "in.off:4: unexpected end of file after 2 of the 3 vertices" },
    { "truncated in faces", "OFF\n3 2 0\n" + tri + "3 0 1 2\n# padding comment\n",
      "in.off:7: unexpected end of file after 1 of the 2 faces" },
    { "vertex count too small", "OFF\n2 1 0\n0 0 0\n1 0 0\n0.5 1 0\n3 0 1 2\n",
      "in.off:5: face 0: expected its vertex count, got '0.5'" },
    { "vertex count too small, integer line", "OFF\n2 1 0\n" + tri + "3 0 1 2\n",
      "in.off:5: face 0 has 0 vertices" },
    { "face count too small", "OFF\n3 1 0\n" + tri + "3 0 1 2\n3 2 1 0\n",
      "in.off:7: unexpected data after the last of the 1 faces" },
    { "short vertex", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2 # pad\n",
      "in.off:3: vertex 0 has 2 coordinates, expected 3" },
    { "non-number coordinate", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
      "in.off:4: vertex 1: coordinate 'x' is not a number" },
    { "number with junk", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0.5.5\n3 0 1 2\n",
      "in.off:5: vertex 2: coordinate '0.5.5' is not a number" },
    { "NaN coordinate", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
      "in.off:4: vertex 1: coordinate 'nan' is not finite" },
    { "infinite coordinate", "OFF\n3 1 0\n0 0 0\n1 0 -inf\n0 1 0\n3 0 1 2\n",
      "in.off:4: vertex 1: coordinate '-inf' is not finite" },
    { "overflowing coordinate", "OFF\n3 1 0\n0 0 0\n1 0 1e999\n0 1 0\n3 0 1 2\n",
      "in.off:4: vertex 1: coordinate '1e999' is not finite" },
    { "face with two vertices", "OFF\n3 1 0\n" + tri + "2 0 1 # pad\n",
      "in.off:6: face 0 has 2 vertices (a polygon needs at least 3)" },
    { "face with negative count", "OFF\n3 1 0\n" + tri + "-3 0 1 2\n",
      "in.off:6: face 0 has -3 vertices" },
    { "face with too few indices", "OFF\n3 1 0\n" + tri + "4 0 1 2\n",
      "in.off:6: face 0 declares 4 vertices but the line has only 3 indices" },
    { "huge polygon size", "OFF\n3 1 0\n" + tri + "2000000000 0 1 2\n",
      "in.off:6: face 0 declares 2000000000 vertices but the line has only 3" },
    { "index out of range", "OFF\n3 1 0\n" + tri + "3 0 1 3\n",
      "in.off:6: face 0: vertex index 3 is out of range [0, 3)" },
    { "negative index", "OFF\n3 1 0\n" + tri + "3 0 -1 2\n",
      "in.off:6: face 0: vertex index -1 is out of range" },
    { "non-integer index", "OFF\n3 1 0\n" + tri + "3 0 1.0 2\n",
      "in.off:6: face 0: vertex index '1.0' is not an integer" },
  };
  for (const Case& c : cases)
  {
    const std::string message = ParseError(c.text);
    EXPECT_EQ(message.rfind(c.expected, 0), 0u)
      << c.what << ": got \"" << message << "\", expected it to start with \"" << c.expected
      << "\"";
  }
}

TEST(OffIO, MissingFileNamesThePath)
{
  try
  {
    ReadOffFile("/nonexistent/partaware/x.off");
    FAIL() << "must throw";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/partaware/x.off: cannot open", 0), 0u)
      << e.what();
  }
}

TEST(OffIO, QuadsAndPolygonsAreFanTriangulated)
{
  const OffMesh off = ParseOff(kCubeQuads, "cube.off");
  ASSERT_EQ(off.polygons.size(), 6u);
  const Triangulation t = TriangulatePolygons(off);
  EXPECT_EQ(t.splitPolygons, 6);
  ASSERT_EQ(t.mesh.NumberOfFaces(), 12);
  EXPECT_EQ(t.polygonOfTriangle, (std::vector<int>{ 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5 }));
  EXPECT_EQ(t.mesh.faces.row(0), (Eigen::RowVector3i(0, 3, 2)));
  EXPECT_EQ(t.mesh.faces.row(1), (Eigen::RowVector3i(0, 2, 1)));
  // the fan keeps the orientation: a closed, consistently oriented, outward unit cube
  const MeshReport r = CheckMesh(t.mesh);
  EXPECT_TRUE(r.IsCleanClosedManifold()) << FormatReport(r);
  EXPECT_NEAR(r.signedVolume, 1.0, 1e-15);

  // a pentagon and a triangle: 3 + 1 triangles, one polygon split
  const OffMesh mixed = ParseOff("OFF\n6 2 0\n0 0 0\n2 0 0\n3 1 0\n1 2 0\n-1 1 0\n5 5 5\n"
                                 "5 0 1 2 3 4\n3 1 5 2\n");
  const Triangulation u = TriangulatePolygons(mixed);
  EXPECT_EQ(u.splitPolygons, 1);
  ASSERT_EQ(u.mesh.NumberOfFaces(), 4);
  EXPECT_EQ(u.polygonOfTriangle, (std::vector<int>{ 0, 0, 0, 1 }));
  EXPECT_EQ(u.mesh.faces.row(2), (Eigen::RowVector3i(0, 3, 4)));
  EXPECT_EQ(u.mesh.faces.row(3), (Eigen::RowVector3i(1, 5, 2)));
  // a convex polygon's fan covers exactly its area
  const MeshReport pr = CheckMesh(u.mesh);
  EXPECT_NEAR(pr.surfaceArea, 5.0 + 0.5 * std::sqrt(54.0), 1e-12); // shoelace 5 + |(-5,5,-2)|/2

  OffMesh bad = mixed;
  bad.polygons[1] = { 0, 1 };
  EXPECT_THROW(TriangulatePolygons(bad), std::invalid_argument);
  bad.polygons[1] = { 0, 1, 6 };
  EXPECT_THROW(TriangulatePolygons(bad), std::invalid_argument);
}

TEST(OffIO, TruncatedAndMutatedFilesNeverCrash)
{
  const std::string valid = std::string("# cube\nOFF\n8 6 12\n") +
    std::string(kCubeQuads).substr(std::string("OFF\n8 6 12\n").size());
  ASSERT_EQ(ParseOff(valid).polygons.size(), 6u);
  const auto checkInvariants = [](const OffMesh& off) {
    for (const auto& p : off.polygons)
    {
      ASSERT_GE(p.size(), 3u);
      for (int v : p)
      {
        ASSERT_GE(v, 0);
        ASSERT_LT(v, off.vertices.rows());
      }
    }
    ASSERT_TRUE(off.vertices.allFinite());
  };
  // every prefix: parses (cut inside the last number) or throws a runtime_error
  int parsedPrefixes = 0;
  for (std::size_t n = 0; n < valid.size(); ++n)
  {
    try
    {
      checkInvariants(ParseOff(valid.substr(0, n)));
      ++parsedPrefixes;
    }
    catch (const std::runtime_error&)
    {
    }
  }
  // only the cut just before the final newline parses (the last index is one digit)
  EXPECT_EQ(parsedPrefixes, 1);

  // random byte mutations: same guarantee (fixed seed)
  std::mt19937 rng(12345);
  const std::string alphabet = "0123456789 -+.eE#\nOFFnaif\t\r3x";
  int thrown = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e)
    {
      const std::size_t pos = rng() % text.size();
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3)
      {
        case 0:
          text[pos] = c;
          break;
        case 1:
          text.insert(text.begin() + static_cast<std::ptrdiff_t>(pos), c);
          break;
        default:
          text.erase(pos, 1);
          break;
      }
    }
    try
    {
      checkInvariants(ParseOff(text));
    }
    catch (const std::runtime_error& e)
    {
      ++thrown;
      ASSERT_NE(std::string(e.what()).find("<string>:"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(thrown, 1000); // most mutations break the file
}

TEST(OffIO, EveryPsbMeshParses)
{
  const fs::path folder = test::PsbOffFolder();
  if (folder.empty())
  {
    GTEST_SKIP() << "PARTAWARE_PSB_DIR not set or has no off/ folder: PSB test skipped";
  }
  const std::vector<fs::path> files = test::OffFilesByNumber(folder);
  ASSERT_FALSE(files.empty());
  double totalMs = 0.0, worstMs = 0.0;
  std::string worstName;
  long long totalFaces = 0;
  for (const fs::path& file : files)
  {
    const auto t0 = std::chrono::steady_clock::now();
    OffMesh off;
    ASSERT_NO_THROW(off = ReadOffFile(file.string())) << file;
    const Triangulation t = TriangulatePolygons(off);
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(t.splitPolygons, 0) << file << ": PSB meshes are triangle meshes";
    EXPECT_GT(off.polygons.size(), 0u) << file;
    EXPECT_TRUE(off.warnings.empty()) << file << ": " << off.warnings.front();
    totalMs += ms;
    totalFaces += static_cast<long long>(off.polygons.size());
    if (ms > worstMs)
    {
      worstMs = ms;
      worstName = file.filename().string() + " (" + std::to_string(off.polygons.size()) +
        " faces)";
    }
  }
  std::printf("[ PSB OFF ] %zu meshes, %lld faces, read + triangulate %.1f ms in total, "
              "%.2f ms per 10K faces; slowest %s: %.2f ms\n",
    files.size(), totalFaces, totalMs, totalMs / (totalFaces / 1e4), worstName.c_str(), worstMs);
}
