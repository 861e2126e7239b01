// ParaViz: transparent huge pages for a VTK array that is about to be filled (the VTK side of
// src/HugePages.h). Call right after SetNumberOfTuples / SetNumberOfValues and before the first
// write: the readers, the point exchange and the vertex cells use it for every array of a rank's
// atoms.
#ifndef vtkParaVizHugePages_h
#define vtkParaVizHugePages_h

#include "HugePages.h"

#include "vtkDataArray.h"
#include "vtkPoints.h"

namespace paraviz
{
/// Advises huge pages for the values of `a` (arrays of the standard layout only). Returns the
/// bytes advised.
inline size_t AdviseHugePages(vtkDataArray* a)
{
  if (!a || a->GetNumberOfValues() == 0 || !a->HasStandardMemoryLayout())
  {
    return 0;
  }
  return paraviz::AdviseHugePages(a->GetVoidPointer(0),
                                  static_cast<size_t>(a->GetNumberOfValues()) *
                                    static_cast<size_t>(a->GetDataTypeSize()));
}

/// The same for the coordinates of `points`.
inline size_t AdviseHugePages(vtkPoints* points)
{
  return points ? paraviz::AdviseHugePages(points->GetData()) : 0;
}
} // namespace paraviz

#endif
