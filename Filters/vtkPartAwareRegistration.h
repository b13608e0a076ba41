/**
 * @class   vtkPartAwareRegistration
 * @brief   vertex correspondence between two meshes by spectral registration with the
 *          part-aware metric (paper §5.2)
 *
 * The part-aware metric on mesh vertices, w(e) = Alpha * G(e) + Gamma * V(e) per mesh edge, with
 * G the edge length and V the square root of the VSI difference of its two vertices (global
 * outlier rule; see partaware::SpectralRegistrationParameters; each term divided by its
 * maximum, as vtkPartAwareMetricFilter does; the vertex VSI is the area-weighted mean of the
 * VSIs of the one-ring faces, see partaware::VertexReaches). Per shape: distances from
 * NumberOfLandmarks farthest-point landmark vertices, Gaussian affinity (sigma = SigmaScale x
 * mean distance), leading EmbeddingDimension non-trivial eigenvectors of the normalised
 * affinity (Nyström; exact when the mesh has no more vertices than landmarks), divided by the
 * trivial one and scaled by the square roots of their eigenvalues (Jain & Zhang 2007). The
 * source embedding is then aligned to the target one: all sign flips and, for near-equal
 * eigenvalues, swapped orders are tried as starts, the best few run a short ICP, the best of
 * those a trimmed orthogonal ICP (TrimFraction of the pairs, MaximumIterations). Each source
 * vertex corresponds to the target vertex nearest to it in the aligned embeddings.
 * See partaware::RegisterShapes.
 *
 * Inputs: port 0 the source mesh, port 1 the target mesh (SetSourceConnection /
 * SetTargetConnection). Both closed, consistently oriented triangle meshes of one connected
 * component; for Gamma > 0 each must carry the cell array VolumetricShapeImageArrayName
 * (vtkPartAwareVolumetricShapeImage), with the same number of directions on both. Empty or
 * non-triangle inputs, several components, a missing or mismatched VSI array, or weights that do
 * not sum to 1 are errors.
 *
 * Outputs:
 * - port 0: the source mesh (shallow copy) with point arrays "CorrespondingVertex" (vtkIdType:
 *   the target vertex id, active scalars) and "CorrespondenceDistance" (double: the distance
 *   between the aligned source embedding and that target vertex's embedding, the ICP residual);
 * - port 1: the aligned source embedding as a point set: one vertex per source vertex at the
 *   first three embedding coordinates (zeros when EmbeddingDimension < 3), point arrays
 *   "Embedding" (EmbeddingDimension components) and "VertexId";
 * - port 2: the target embedding, likewise.
 *
 * @sa vtkPartAwareVolumetricShapeImage vtkPartAwareSegmentation
 */
#ifndef vtkPartAwareRegistration_h
#define vtkPartAwareRegistration_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class PARTAWAREFILTERS_EXPORT vtkPartAwareRegistration : public vtkPolyDataAlgorithm
{
public:
  static vtkPartAwareRegistration* New();
  vtkTypeMacro(vtkPartAwareRegistration, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The source mesh (input port 0) and the target mesh (input port 1). */
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSourceData(vtkDataObject* data) { this->SetInputData(0, data); }
  void SetTargetData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /**
   * Weight of the geodesic (edge length) term. Range [0, 1]; default 0.1 (the paper's
   * registration setting). Alpha + Gamma must be 1 (checked at update time).
   */
  vtkSetClampMacro(Alpha, double, 0.0, 1.0);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /**
   * Weight of the VSI term. Range [0, 1]; default 0.9 (the paper's registration setting).
   * Gamma = 0 gives the geodesic-only baseline and needs no VSI arrays.
   */
  vtkSetClampMacro(Gamma, double, 0.0, 1.0);
  vtkGetMacro(Gamma, double);
  ///@}

  ///@{
  /**
   * Landmark vertices of the Nyström approximation (per shape). Range [1, 100000]; default
   * 300. Memory O(landmarks x vertices).
   */
  vtkSetClampMacro(NumberOfLandmarks, int, 1, 100000);
  vtkGetMacro(NumberOfLandmarks, int);
  ///@}

  ///@{
  /**
   * Dimension k of the spectral embeddings (non-trivial eigenvectors). Range [1, 10]; default 6.
   * The sign search tries 2^k starts.
   */
  vtkSetClampMacro(EmbeddingDimension, int, 1, 10);
  vtkGetMacro(EmbeddingDimension, int);
  ///@}

  ///@{
  /**
   * Width of the Gaussian affinity as a multiple of the mean landmark distance. Range
   * [0.001, 100]; default 1 (0.5 gave more mirror-image matches on the benchmark). When the
   * affinity of either mesh has fewer than EmbeddingDimension + 1 significant eigenvalues
   * (a kernel too wide for the shape) both are embedded again with half the width, at most
   * three times; GetSigmaScaleUsed() tells the width used.
   */
  vtkSetClampMacro(SigmaScale, double, 0.001, 100.0);
  vtkGetMacro(SigmaScale, double);
  ///@}

  ///@{
  /**
   * Iterations of the final ICP (it stops earlier when no correspondence changes). Range
   * [0, 1000]; default 30.
   */
  vtkSetClampMacro(MaximumIterations, int, 0, 1000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * Fraction of the pairs with the smallest residuals each ICP iteration fits (trimmed ICP).
   * Range [0.05, 1]; default 0.9.
   */
  vtkSetClampMacro(TrimFraction, double, 0.05, 1.0);
  vtkGetMacro(TrimFraction, double);
  ///@}

  ///@{
  /**
   * OpenMP threads; 0 = the OpenMP default. Range [0, 1024]; default 0. Results do not depend
   * on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Name of the VSI cell array of both inputs. Default "VolumetricShapeImage".
   */
  vtkSetStringMacro(VolumetricShapeImageArrayName);
  vtkGetStringMacro(VolumetricShapeImageArrayName);
  ///@}

  /** Sign/order candidates scored, final ICP iterations and its trimmed RMS residual, of the
   * last update. */
  vtkGetMacro(NumberOfCandidates, int);
  vtkGetMacro(NumberOfIterations, int);
  vtkGetMacro(TrimmedResidual, double);
  /** The kernel width used by the last update: SigmaScale, or SigmaScale / 2, / 4, / 8 when the
   * affinity had too few significant eigenvalues for EmbeddingDimension. */
  vtkGetMacro(SigmaScaleUsed, double);

protected:
  vtkPartAwareRegistration();
  ~vtkPartAwareRegistration() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Alpha = 0.1;
  double Gamma = 0.9;
  int NumberOfLandmarks = 300;
  int EmbeddingDimension = 6;
  double SigmaScale = 1.0;
  int MaximumIterations = 30;
  double TrimFraction = 0.9;
  int NumberOfThreads = 0;
  char* VolumetricShapeImageArrayName = nullptr;

  int NumberOfCandidates = 0;
  int NumberOfIterations = 0;
  double TrimmedResidual = 0.0;
  double SigmaScaleUsed = 0.0;

private:
  vtkPartAwareRegistration(const vtkPartAwareRegistration&) = delete;
  void operator=(const vtkPartAwareRegistration&) = delete;
};

#endif
