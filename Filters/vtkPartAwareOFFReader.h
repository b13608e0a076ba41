/**
 * @class   vtkPartAwareOFFReader
 * @brief   read an ASCII Object File Format (.off) polygon mesh
 *
 * VTK 9.1 has no OFF reader; the Princeton Segmentation Benchmark ships its meshes as OFF.
 * The output is a vtkPolyData with the file's vertices as points and its faces as polys, in
 * file order (so a .seg file's line i is output cell i). Polygons with more than three corners
 * are kept as they are; the PartAware filters triangulate them (with a warning).
 *
 * Accepted syntax: the Geomview OFF header (`OFF`, and the `COFF`/`NOFF`/`STOFF`... variants,
 * whose extra per-vertex values are ignored), the counts on the header line or the next one,
 * one vertex and one face per line, `#` comments and blank lines anywhere.
 *
 * A malformed file (truncated, wrong counts, non-numbers, indices out of range, NaN or infinite
 * coordinates, faces with fewer than 3 corners) gives a VTK error naming the file and line, an
 * empty output, and RequestData returns 0. Oddities the parser tolerates are VTK warnings.
 *
 * @sa vtkPartAwareSegmentationReader vtkPLYReader vtkOBJReader
 */
#ifndef vtkPartAwareOFFReader_h
#define vtkPartAwareOFFReader_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class PARTAWAREFILTERS_EXPORT vtkPartAwareOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPartAwareOFFReader* New();
  vtkTypeMacro(vtkPartAwareOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read. Default: none (an error at update time).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkPartAwareOFFReader();
  ~vtkPartAwareOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkPartAwareOFFReader(const vtkPartAwareOFFReader&) = delete;
  void operator=(const vtkPartAwareOFFReader&) = delete;
};

#endif
