// Tests of the spectral registration (SpectralRegistration.h): identity, rigid motion, a
// stretched part with known correspondence, thread-count independence, bad input.
#include "SpectralRegistration.h"

#include "RayCaster.h"
#include "ReferencePoints.h"
#include "ShortestPaths.h"
#include "VertexGraph.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace partaware;

namespace
{

/// An icosphere with three bumps of different heights at generic positions (no mirror or
/// rotational symmetry, so the correspondence is unique), stretched by 1.3 along x. The largest
/// bump points along about +x.
TriangleMesh Blob(int levels)
{
  TriangleMesh m = test::MakeIcosphere(levels);
  const Eigen::Vector3d centres[3] = { Eigen::Vector3d(1, 0.2, 0.1).normalized(),
    Eigen::Vector3d(-0.3, 1, 0.4).normalized(), Eigen::Vector3d(0.2, -0.5, 1).normalized() };
  const double heights[3] = { 0.8, 0.5, 0.3 };
  for (int i = 0; i < m.NumberOfVertices(); ++i)
  {
    const Eigen::Vector3d p = m.vertices.row(i).transpose();
    double r = 1.0;
    for (int b = 0; b < 3; ++b)
      r += heights[b] * std::exp(-(p - centres[b]).squaredNorm() / (2 * 0.3 * 0.3));
    m.vertices.row(i) << 1.3 * r * p.x(), r * p.y(), r * p.z();
  }
  return m;
}

MetricWeights Weights(double alpha, double gamma)
{
  MetricWeights w;
  w.geodesic = alpha;
  w.angular = 0.0;
  w.vsi = gamma;
  w.sdf = 0.0;
  return w;
}

/// Face VSIs as the filters compute them (default reference points and VSIs; Embree).
ReachMatrix FaceReaches(const TriangleMesh& mesh)
{
  const auto caster = CreateRayCaster("embree", mesh);
  const ReferencePoints refs = ComputeReferencePoints(
    mesh, ComputeFaceGeometry(mesh), BuildDualGraph(mesh), *caster, ReferencePointParameters());
  return ComputeVolumetricShapeImages(mesh, refs.points, *caster, {}).reaches;
}

/// Mean and maximum geodesic error (fraction of the geodesic diameter, along mesh edges of
/// `target`) of a correspondence whose truth is the identity.
std::pair<double, double> IdentityError(const TriangleMesh& target, const std::vector<int>& found)
{
  const DualGraph g = BuildVertexGraph(target);
  const ShortestPaths paths(g, EdgeLengthWeights(target, g));
  const std::vector<double> from0 = paths.Distances({ 0 });
  const int far = static_cast<int>(std::max_element(from0.begin(), from0.end()) - from0.begin());
  const std::vector<double> fromFar = paths.Distances({ far });
  const double diameter = *std::max_element(fromFar.begin(), fromFar.end());
  double sum = 0, worst = 0;
  int count = 0;
  for (int v = 0; v < target.NumberOfVertices(); v += 7)
  {
    const double e = paths.Distances({ v })[found[v]] / diameter;
    sum += e;
    worst = std::max(worst, e);
    ++count;
  }
  return { sum / count, worst };
}

/// The blob is small and smooth: with the default kernel width (the mean distance) its affinity
/// has too few significant eigenvalues for 6 dimensions, so the tests use half of it.
SpectralRegistrationParameters Params(int landmarks)
{
  SpectralRegistrationParameters p;
  p.numberOfLandmarks = landmarks;
  p.sigmaScale = 0.5;
  return p;
}

} // namespace

TEST(SpectralRegistration, IdentityPairGivesIdentity)
{
  const TriangleMesh m = Blob(3); // 642 vertices
  for (int landmarks : { 1000, 120 }) // exact, then Nyström
  {
    const ShapeRegistration r =
      RegisterShapes(m, ReachMatrix(), m, ReachMatrix(), Weights(1, 0), Params(landmarks));
    EXPECT_EQ(r.source.exact, landmarks >= m.NumberOfVertices());
    ASSERT_EQ(static_cast<int>(r.registration.correspondence.size()), m.NumberOfVertices());
    for (int v = 0; v < m.NumberOfVertices(); ++v)
      ASSERT_EQ(r.registration.correspondence[v], v) << "landmarks " << landmarks;
    EXPECT_LT(r.registration.residuals.maxCoeff(), 1e-9);
    // 2^6 sign patterns times the orders of near-equal eigenvalue pairs
    EXPECT_EQ(r.registration.candidates % 64, 0);
    EXPECT_GE(r.registration.candidates, 64);
  }
}

TEST(SpectralRegistration, RigidlyMovedCopyGivesNearIdentity)
{
  const TriangleMesh m = Blob(3);
  TriangleMesh moved = m;
  const Eigen::Matrix3d rot =
    (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  for (int i = 0; i < m.NumberOfVertices(); ++i)
    moved.vertices.row(i) = (rot * m.vertices.row(i).transpose()).transpose() +
      Eigen::RowVector3d(5, -3, 2);
  const ShapeRegistration r =
    RegisterShapes(m, ReachMatrix(), moved, ReachMatrix(), Weights(1, 0), Params(120));
  const auto [mean, worst] = IdentityError(moved, r.registration.correspondence);
  EXPECT_LT(mean, 1e-3) << "worst " << worst;
  if (HasEmbree())
  {
    // With the VSI term the metric is invariant only up to the sampling of the fixed global
    // ray directions (the rays do not rotate with the shape).
    const ShapeRegistration v =
      RegisterShapes(m, FaceReaches(m), moved, FaceReaches(moved), Weights(0.1, 0.9), Params(120));
    const auto [vmean, vworst] = IdentityError(moved, v.registration.correspondence);
    EXPECT_LT(vmean, 0.02) << "worst " << vworst;
  }
}

TEST(SpectralRegistration, StretchedPartHasBoundedError)
{
  // The largest bump, everything beyond the plane x = 1.2, is stretched along x by 1.5; same
  // connectivity, so the truth is the identity.
  const TriangleMesh m = Blob(3);
  TriangleMesh stretched = m;
  for (int i = 0; i < m.NumberOfVertices(); ++i)
    if (m.vertices(i, 0) > 1.2)
      stretched.vertices(i, 0) = 1.2 + 1.5 * (m.vertices(i, 0) - 1.2);
  const ShapeRegistration r =
    RegisterShapes(m, ReachMatrix(), stretched, ReachMatrix(), Weights(1, 0), Params(120));
  const auto [mean, worst] = IdentityError(stretched, r.registration.correspondence);
  // measured: mean 0.0020, worst 0.096 of the geodesic diameter
  EXPECT_LT(mean, 0.01) << "worst " << worst;
  EXPECT_LT(worst, 0.2);
  if (HasEmbree())
  {
    const ShapeRegistration v = RegisterShapes(
      m, FaceReaches(m), stretched, FaceReaches(stretched), Weights(0.1, 0.9), Params(120));
    const auto [vmean, vworst] = IdentityError(stretched, v.registration.correspondence);
    // measured: mean 0.015, worst 0.067
    EXPECT_LT(vmean, 0.04) << "worst " << vworst;
    EXPECT_LT(vworst, 0.2);
  }
}

TEST(SpectralRegistration, ResultDoesNotDependOnThreads)
{
  const TriangleMesh m = Blob(3);
  TriangleMesh other = m;
  for (int i = 0; i < m.NumberOfVertices(); ++i)
    other.vertices(i, 1) *= 1.0 + 0.2 * m.vertices(i, 0);
  SpectralRegistrationParameters p = Params(150);
  p.numberOfThreads = 1;
  const ShapeRegistration one =
    RegisterShapes(m, ReachMatrix(), other, ReachMatrix(), Weights(1, 0), p);
  p.numberOfThreads = 2;
  const ShapeRegistration two =
    RegisterShapes(m, ReachMatrix(), other, ReachMatrix(), Weights(1, 0), p);
  EXPECT_EQ(one.registration.correspondence, two.registration.correspondence);
  EXPECT_EQ(one.registration.residuals, two.registration.residuals);
  EXPECT_EQ(one.source.coordinates, two.source.coordinates);
  EXPECT_EQ(one.registration.rotation, two.registration.rotation);
}

TEST(SpectralRegistration, EmbeddingIsNormalisedAndRotationOrthogonal)
{
  const TriangleMesh m = Blob(3);
  const ShapeRegistration r =
    RegisterShapes(m, ReachMatrix(), m, ReachMatrix(), Weights(1, 0), Params(120));
  const int k = static_cast<int>(r.source.coordinates.cols());
  EXPECT_EQ(k, 6);
  for (int j = 0; j + 1 < k; ++j)
    EXPECT_GE(r.source.eigenvalues(j), r.source.eigenvalues(j + 1));
  const Eigen::MatrixXd& rot = r.registration.rotation;
  EXPECT_LT((rot.transpose() * rot - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff(), 1e-9);
  // columns scaled by sqrt(eigenvalue): their mean square over the vertices is close to
  // lambda (exactly so in the degree-weighted mean)
  for (int j = 0; j < k; ++j)
  {
    const double ms = r.source.coordinates.col(j).squaredNorm() / m.NumberOfVertices();
    EXPECT_NEAR(ms / r.source.eigenvalues(j), 1.0, 0.5) << "column " << j;
  }
}

TEST(SpectralRegistration, LargestDimensionKeepsTheCandidateCap)
{
  const TriangleMesh m = Blob(2); // 162 vertices: exact
  SpectralRegistrationParameters p = Params(500);
  p.embeddingDimension = 10;
  const ShapeRegistration r = RegisterShapes(m, ReachMatrix(), m, ReachMatrix(), Weights(1, 0), p);
  EXPECT_EQ(r.source.coordinates.cols(), 10);
  EXPECT_LE(r.registration.candidates, 4096);
  EXPECT_EQ(r.registration.candidates % 1024, 0);
  for (int v = 0; v < m.NumberOfVertices(); ++v)
    ASSERT_EQ(r.registration.correspondence[v], v);
}

TEST(SpectralRegistration, TooWideKernelIsHalved)
{
  // the default width (1 x the mean distance) is too wide for the small blob: both shapes are
  // embedded again with half the width, and the identity is still found
  const TriangleMesh m = Blob(3);
  SpectralRegistrationParameters p = Params(120);
  p.sigmaScale = 1.0;
  std::vector<double> fractions;
  const ShapeRegistration r =
    RegisterShapes(m, ReachMatrix(), m, ReachMatrix(), Weights(1, 0), p, [&](double f) {
      fractions.push_back(f);
      return true;
    });
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end())) << "progress went back";
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  EXPECT_LT(r.sigmaScale, 1.0);
  EXPECT_GE(r.sigmaScale, 0.125);
  EXPECT_EQ(r.source.sigma, r.target.sigma);
  for (int v = 0; v < m.NumberOfVertices(); ++v)
    ASSERT_EQ(r.registration.correspondence[v], v);
  // without the fallback the embedding itself refuses
  const DualGraph g = BuildVertexGraph(m);
  EXPECT_THROW(ComputeShapeEmbedding(g, EdgeLengthWeights(m, g), p), RankDeficientAffinity);
}

TEST(SpectralRegistration, BadInputThrows)
{
  const TriangleMesh m = Blob(2);
  // two components
  TriangleMesh two = m;
  const int nv = m.NumberOfVertices(), nf = m.NumberOfFaces();
  two.vertices.conservativeResize(2 * nv, 3);
  two.faces.conservativeResize(2 * nf, 3);
  for (int i = 0; i < nv; ++i)
    two.vertices.row(nv + i) = m.vertices.row(i) + Eigen::RowVector3d(10, 0, 0);
  for (int f = 0; f < nf; ++f)
    two.faces.row(nf + f) = m.faces.row(f).array() + nv;
  EXPECT_THROW(RegisterShapes(m, ReachMatrix(), two, ReachMatrix(), Weights(1, 0), Params(50)),
    std::invalid_argument);
  EXPECT_NE(CheckRegistrationMesh(two, 8).find("2 connected components"), std::string::npos);
  // empty, too small, bad parameters, VSI weight without reaches
  EXPECT_THROW(RegisterShapes(TriangleMesh(), ReachMatrix(), m, ReachMatrix(), Weights(1, 0),
                 Params(50)),
    std::invalid_argument);
  SpectralRegistrationParameters bad = Params(50);
  bad.embeddingDimension = 11;
  EXPECT_THROW(RegisterShapes(m, ReachMatrix(), m, ReachMatrix(), Weights(1, 0), bad),
    std::invalid_argument);
  // a kernel so wide that the affinity has fewer than k + 1 significant eigenvalues
  bad = Params(50);
  bad.sigmaScale = 20.0;
  try
  {
    RegisterShapes(m, ReachMatrix(), m, ReachMatrix(), Weights(1, 0), bad);
    ADD_FAILURE() << "no exception for a rank-deficient affinity";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("significant eigenvalues"), std::string::npos) << e.what();
  }
  bad = Params(50);
  bad.trimFraction = 0.0;
  EXPECT_FALSE(bad.Validate().empty());
  EXPECT_THROW(RegisterShapes(m, ReachMatrix(), m, ReachMatrix(), Weights(0.1, 0.9), Params(50)),
    std::invalid_argument);
  // progress can cancel
  EXPECT_THROW(RegisterShapes(m, ReachMatrix(), m, ReachMatrix(), Weights(1, 0), Params(50),
                 [](double f) { return f < 0.5; }),
    Aborted);
}
