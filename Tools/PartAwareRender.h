// Off-screen pictures of PartAware results (the tool's --png and `render`, the examples).
//
// Colours follow the paper (§3): scalar fields by linear interpolation of the hue, blue for small
// values, red for large (HSL hue 240° -> 0° at full saturation and lightness 0.5, which is the
// same ramp as HSV hue 0.667 -> 0 at full saturation and value); 10 iso-contours from 0 up to the
// maximum (Fig. 1) drawn as black lines from the point-interpolated field; segments in distinct
// colours with their boundaries in black; points (reference points, sources, samples) as dots.
//
// Camera (fixed and documented): orthographic-free perspective view of the bounding box from the
// direction `view` (default "iso" = (1, 0.6, 1.4) normalised; "x", "y", "z", "-x", "-y", "-z"
// look along that axis towards the centre) with view-up `up` (default +y), zoomed so the mesh's
// bounding sphere fills the panel (30° view angle), white background, no multisampling, fixed
// size. Each panel of a side-by-side picture uses the same direction (unless the panel sets its
// own), framed on its own mesh; with RenderOptions::columns the panels form a grid.
#pragma once

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;

namespace partaware
{
namespace tool
{

struct RenderPanel
{
  enum class Mode
  {
    Plain,       ///< grey surface
    ScalarField, ///< hue ramp of a cell or point array + iso-contours
    Labels,      ///< distinct colour per integer label + boundaries
    PointColours ///< RGB straight from a 3-component unsigned char point array
  };
  vtkSmartPointer<vtkPolyData> mesh;
  Mode mode = Mode::Plain;
  std::string arrayName;        ///< the field or label array (cell data preferred)
  int contours = 10;            ///< ScalarField: iso-contours from 0 to the maximum (0 = none)
  vtkSmartPointer<vtkPolyData> points; ///< optional dots drawn over the surface
  double pointColor[3] = { 0.1, 0.2, 0.9 };
  double pointRadius = 0; ///< dot radius, fraction of the bounding-box diagonal (0 = automatic)
  std::string title;
  std::string view; ///< camera direction of this panel ("" = RenderOptions::view)
  std::string up;   ///< view-up axis of this panel ("" = RenderOptions::up)
};

struct RenderOptions
{
  static constexpr int kMinimumSide = 16; ///< of a panel, in pixels
  static constexpr int kMaximumSide = 8192;
  int width = 800;  ///< of each panel, in pixels
  int height = 800;
  std::string view = "iso";
  std::string up = "y"; ///< view-up axis: x, y or z (the bundled T and snake are z-up)
  bool surfaceOpacityForPoints = false; ///< draw the surface translucent so inner dots show
  int columns = 0; ///< panels per row (0 = all in one row); rows fill from the top
};

/// The hue ramp of scalar fields; only tests change it (to show that an image test catches a
/// wrong colour map).
struct LookupOverride
{
  double hueStart = 0.6667; ///< blue, for the smallest value
  double hueEnd = 0.0;      ///< red, for the largest
};

/// The off-screen render window with the panels side by side, rendered once (for image tests:
/// hand it to vtkTesting). Needs an X display.
/// Throws std::runtime_error unless an X server accepts connections at DISPLAY (VTK 9.1's X
/// render window aborts the process otherwise). Commands call it while checking their
/// arguments, before any work, so that nothing is written when a picture cannot be made.
void RequireXDisplay();

vtkSmartPointer<vtkRenderWindow> BuildRenderWindow(const std::vector<RenderPanel>& panels,
  const RenderOptions& options, const LookupOverride& lut = LookupOverride());

/// Renders the panels side by side into a PNG at `path` (WritePng). Needs an X display (run under xvfb-run -a where there is none). Throws
/// std::runtime_error on a bad view name, an unknown array, or a write failure.
void RenderToPng(const std::vector<RenderPanel>& panels, const RenderOptions& options,
  const std::string& path);

/// The panels side by side as an RGB image (what RenderToPng writes), for composing pictures
/// (e.g. grids of panels, Examples/Cxx/PaperFigures.cxx). Needs an X display.
vtkSmartPointer<vtkImageData> RenderToImage(
  const std::vector<RenderPanel>& panels, const RenderOptions& options);

/// Writes `image` as a PNG at `path`, completely or not at all (WriteFileAtomically).
/// Throws std::runtime_error when it cannot be written.
void WritePng(vtkImageData* image, const std::string& path);

} // namespace tool
} // namespace partaware
