// ParaViz: the root's paste of the final image (vtkParaVizImageCompositor::PushImageToScreen):
// the viewport cleared, the image's quad and ParaView's FXAA drawn only inside the bands of
// rows that hold pixels.
#include "vtkParaVizImageCompositor.h"

#include "vtkParaVizCoreAdapters.h"
#include "vtkParaVizImageCompositorInternals.h"

#include <vtkFXAAOptions.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtkRenderWindow.h>
#include <vtk_glew.h>

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkParaVizFXAAFilter);

namespace
{
/**
 * Where `image` is not 0 (transparent black), grown by `grow` pixels: `bounds` the smallest
 * rectangle holding every such pixel, and `bands` one rectangle per `bandRows` rows (bottom to
 * top, empty bands left out) holding every pixel of those rows within `grow` pixels (x and y) of
 * such a pixel. Empty when there is none. One scan: each row from both ends.
 */
void NonZeroBands(const paraviz::SubImage& image, int grow, int bandRows,
                  paraviz::PixelRectangle& bounds, std::vector<paraviz::PixelRectangle>& bands)
{
  const int w = image.Width, h = image.Height;
  bounds = paraviz::PixelRectangle();
  bands.clear();
  std::vector<int> rowX0(h, w), rowX1(h, 0); // the row's non-zero pixels [X0, X1); X0 = w: none
  for (int y = 0; y < h; ++y)
  {
    const uint32_t* row = image.Color.data() + static_cast<size_t>(y) * w;
    const uint32_t* first = std::find_if(row, row + w, [](uint32_t p) { return p != 0; });
    if (first == row + w)
    {
      continue;
    }
    const uint32_t* last = row + w - 1;
    while (*last == 0)
    {
      --last;
    }
    rowX0[y] = static_cast<int>(first - row);
    rowX1[y] = static_cast<int>(last - row) + 1;
  }
  for (int y0 = 0; y0 < h; y0 += bandRows)
  {
    const int y1 = std::min(y0 + bandRows, h);
    paraviz::PixelRectangle band;
    band.X0 = w;
    for (int y = std::max(y0 - grow, 0); y < std::min(y1 + grow, h); ++y)
    {
      band.X0 = std::min(band.X0, rowX0[y]);
      band.X1 = std::max(band.X1, rowX1[y]);
    }
    if (band.X0 >= band.X1)
    {
      continue;
    }
    band.X0 = std::max(band.X0 - grow, 0);
    band.X1 = std::min(band.X1 + grow, w);
    band.Y0 = y0;
    band.Y1 = y1;
    bands.push_back(band);
    if (bounds.IsEmpty())
    {
      bounds = band;
    }
    bounds.X0 = std::min(bounds.X0, band.X0);
    bounds.X1 = std::max(bounds.X1, band.X1);
    bounds.Y1 = band.Y1;
  }
  // The bands are whole bandRows rows: bring the bounds' rows to the grown non-zero rows.
  if (!bounds.IsEmpty())
  {
    int first = 0, last = h - 1;
    while (rowX0[first] >= w)
    {
      ++first;
    }
    while (rowX0[last] >= w)
    {
      --last;
    }
    bounds.Y0 = std::max(first - grow, 0);
    bounds.Y1 = std::min(last + 1 + grow, h);
  }
}
} // namespace

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::PushImageToScreen()
{
  vtkInternals& internals = *this->Internals;
  vtkRawImage& raw = this->Image;
  const paraviz::SubImage& image = internals.Image;
  vtkOpenGLRenderer* renderer = this->Renderer;
  auto* window =
    renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  int size[2] = { 0, 0 }, low[2] = { 0, 0 };
  if (renderer)
  {
    renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &low[0], &low[1]);
  }
  // Only the compositor's own final image, pasted 1:1 (no tiles, no magnified screenshot),
  // outside selection: otherwise the base class's whole paste.
  if (!this->PasteNonEmptyRectangleOnly || !window || !raw.IsValid() ||
      raw.GetRawPtr() != internals.Pixels.GetPointer() || raw.GetWidth() != image.Width ||
      raw.GetHeight() != image.Height || size[0] != image.Width || size[1] != image.Height ||
      renderer->GetSelector())
  {
    if (raw.IsValid())
    {
      internals.PixelsPasted = static_cast<long long>(raw.GetWidth()) * raw.GetHeight();
    }
    this->Superclass::PushImageToScreen();
    return;
  }
  // FXAA changes a pixel only where one of its 4 neighbours differs from it: 1 pixel would do.
  paraviz::PixelRectangle r;
  std::vector<paraviz::PixelRectangle>& bands = internals.Bands;
  NonZeroBands(image, /*grow=*/2, /*bandRows=*/16, r, bands);
  vtkOpenGLState* state = window->GetState();
  // What the base class's vtkRawImage::PushToViewport does, the quad under the scissor box.
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglViewport(low[0], low[1], size[0], size[1]);
  state->vtkglScissor(low[0], low[1], size[0], size[1]);
  renderer->Clear();
  // The clear (and the draw below) may leave OpenGL's scissor state other than the state's
  // cache says (seen: the test off, the cache on, and FXAA then ran on every pixel): read it.
  state->ResetEnumState(GL_SCISSOR_TEST);
  const bool scissorTest = state->GetEnumState(GL_SCISSOR_TEST);
  auto scissor = [&](const paraviz::PixelRectangle& box)
  {
    state->ResetEnumState(GL_SCISSOR_TEST);
    state->ResetGLScissorState();
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglScissor(low[0] + box.X0, low[1] + box.Y0, box.X1 - box.X0, box.Y1 - box.Y0);
  };
  paraviz::PixelRectangle whole;
  whole.X1 = size[0];
  whole.Y1 = size[1];
  if (!r.IsEmpty())
  {
    scissor(r);
    raw.PushToFrameBuffer(renderer, /*blend=*/this->GetFixBackground());
  }
  internals.PixelsPasted = r.NumberOfPixels();
  if (internals.UseFXAA)
  {
    vtkFXAAOptions* options = renderer->GetFXAAOptions();
    // FXAA leaves a plain background as it is only when its contrast test cannot pass between
    // equal neighbours (a positive hard threshold).
    const bool plain = !renderer->GetGradientBackground() && !renderer->GetTexturedBackground() &&
      (!options || options->GetHardContrastThreshold() > 0);
    if (!plain)
    {
      internals.PixelsPasted = static_cast<long long>(size[0]) * size[1];
    }
    if (!plain || !r.IsEmpty())
    {
      if (!internals.FXAAFilter)
      {
        internals.FXAAFilter = vtkSmartPointer<vtkParaVizFXAAFilter>::New();
      }
      internals.FXAAFilter->UpdateConfiguration(options);
      // The filter copies the whole viewport and draws its quad over it: the same texture
      // coordinates as the base class's, only fewer fragments.
      if (!plain)
      {
        bands.assign(1, whole);
      }
      internals.FXAAFilter->ExecuteInBoxes(renderer, bands.size(),
                                           [&](size_t i) { scissor(bands[i]); });
    }
  }
  // As the base class leaves it: the viewport's scissor box, the test as the clear left it.
  scissor(whole);
  if (!scissorTest)
  {
    state->vtkglDisable(GL_SCISSOR_TEST);
  }
}
