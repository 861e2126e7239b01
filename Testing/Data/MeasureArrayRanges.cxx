// Not a test: the range and the finite range of one-component arrays with a ghost array, as
// ParaView's data information asks for them (vtkFieldData::GetRange / GetFiniteRange on a fresh
// point data, i.e. an empty cache), with VTK's arrays and with the ParaViz range arrays
// (vtkParaVizRangeArrays.h), side by side in one run. Prints a table: milliseconds per array
// (best of 3) and the ratio.
//
// Usage: MeasureArrayRanges [values per array, default 4500000: a rank of 16.7 M atoms on 4]
#include "vtkParaVizRangeArrays.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace
{
/// Best of 3: milliseconds for the range and the finite range of `a` with `ghosts`.
double Milliseconds(vtkDataArray* a, vtkUnsignedCharArray* ghosts)
{
  double best = 1e30;
  for (int rep = 0; rep < 3; ++rep)
  {
    vtkNew<vtkPointData> pd;
    pd->AddArray(a);
    pd->AddArray(ghosts);
    double r[2];
    const auto t0 = std::chrono::steady_clock::now();
    pd->GetRange(0, r, 0);
    pd->GetFiniteRange(0, r, 0);
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return best;
}

/// Best of 3: milliseconds for what the data information asks of the points (no ghosts, the
/// array's own cache emptied first): each coordinate's and the magnitude's range and finite range.
double PointsMilliseconds(vtkDataArray* a)
{
  double best = 1e30;
  for (int rep = 0; rep < 3; ++rep)
  {
    a->Modified(); // the cached ranges are stale now
    double r[2];
    const auto t0 = std::chrono::steady_clock::now();
    for (int comp = -1; comp < 3; ++comp)
    {
      a->GetRange(r, comp);
      a->GetFiniteRange(r, comp);
    }
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return best;
}
} // namespace

int main(int argc, char* argv[])
{
  const vtkIdType n = argc > 1 ? std::atoll(argv[1]) : 4500000;
  if (n <= 0)
  {
    std::fprintf(stderr, "usage: MeasureArrayRanges [values per array > 0]\n");
    return 1;
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1000, 1000);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    ghosts->SetValue(i, i >= n - n / 10 ? vtkDataSetAttributes::DUPLICATEPOINT : 0);
  }
  std::printf("range + finite range of one array of %lld values with a ghost array "
              "(milliseconds, best of 3)\n",
              static_cast<long long>(n));
  std::printf("| type | VTK | ParaViz | VTK / ParaViz |\n|---|---|---|---|\n");
  for (int type : { VTK_DOUBLE, VTK_FLOAT, VTK_ID_TYPE, VTK_INT, VTK_UNSIGNED_CHAR })
  {
    vtkSmartPointer<vtkDataArray> plain =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
    vtkSmartPointer<vtkDataArray> ranged = paraviz::NewRangeArray(type);
    for (vtkDataArray* a : { plain.Get(), ranged.Get() })
    {
      a->SetName("a");
      a->SetNumberOfTuples(n);
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double v = type == VTK_UNSIGNED_CHAR ? std::fabs(u(rng)) / 8 : u(rng);
      plain->SetTuple1(i, v);
      ranged->SetTuple1(i, v);
    }
    const double vtk = Milliseconds(plain, ghosts);
    const double ours = Milliseconds(ranged, ghosts);
    std::printf("| %s | %.1f | %.1f | %.1f |\n", plain->GetDataTypeAsString(), vtk, ours,
                vtk / ours);
  }
  // The points: 3 doubles a tuple.
  vtkSmartPointer<vtkDataArray> plain =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(VTK_DOUBLE));
  vtkSmartPointer<vtkDataArray> ranged = paraviz::NewRangeArray(VTK_DOUBLE);
  for (vtkDataArray* a : { plain.Get(), ranged.Get() })
  {
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
  }
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    const double v = u(rng);
    plain->SetVariantValue(i, vtkVariant(v));
    ranged->SetVariantValue(i, vtkVariant(v));
  }
  const double vtk = PointsMilliseconds(plain);
  const double ours = PointsMilliseconds(ranged);
  std::printf("| points (3 x double; each coordinate and the magnitude, no ghosts) | %.1f | %.1f | "
              "%.1f |\n",
              vtk, ours, vtk / ours);
  return 0;
}
