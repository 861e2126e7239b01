// ParaViz: VTK's numeric arrays whose ranges skipping ghosts take one branch-free pass
// (src/ValueRange.h) instead of VTK 9.2's element-by-element dispatch (an order of magnitude
// faster).
//
// ParaView computes the range and the finite range of every array of a dataset for its data
// information (vtkFieldData::GetRange, which hands the ghost flags to the array's
// ComputeScalarRange / ComputeFiniteScalarRange) and again for each shallow copy on the way to the
// view; for 16.7 M atoms on 4 ranks that was seconds of the first image. The readers and the
// point exchange make their arrays with paraviz::NewRangeArray, so every shallow copy downstream
// (the same array objects) and every NewInstance of them keeps the fast ranges.
//
// vtkParaVizRangeArray<vtkDoubleArray> is a vtkDoubleArray (IsA, SafeDownCast, array dispatch and
// the Python wrapping see the VTK class); only the two range methods differ, for one-component
// arrays with tuples: the same values as VTK's (TestParaVizRangeArrays compares them with the VTK
// class on NaN, infinities, signed zeros, ghosts and every flag mask). Other arrays (several
// components, no tuples) and the magnitude ranges use VTK's own code.
#ifndef vtkParaVizRangeArrays_h
#define vtkParaVizRangeArrays_h

#include "ValueRange.h"

#include <vtkDataArray.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>
#include <vtkTypeTraits.h>

template <class ArrayT>
class vtkParaVizRangeArray : public ArrayT
{
public:
  vtkTemplateTypeMacro(vtkParaVizRangeArray<ArrayT>, ArrayT);
  static vtkParaVizRangeArray* New() { VTK_STANDARD_NEW_BODY(vtkParaVizRangeArray); }

protected:
  vtkParaVizRangeArray() = default;
  ~vtkParaVizRangeArray() override = default;

  using ArrayT::ComputeFiniteScalarRange;
  using ArrayT::ComputeScalarRange;
  bool ComputeScalarRange(double* ranges, const unsigned char* ghosts,
                          unsigned char ghostsToSkip) override
  {
    return this->OnePassRange(ranges, ghosts, ghostsToSkip, false);
  }
  bool ComputeFiniteScalarRange(double* ranges, const unsigned char* ghosts,
                                unsigned char ghostsToSkip) override
  {
    return this->OnePassRange(ranges, ghosts, ghostsToSkip, true);
  }

private:
  using ValueType = typename ArrayT::ValueType;

  /// One component with tuples: one pass; anything else: VTK's own code.
  bool OnePassRange(double* ranges, const unsigned char* ghosts, unsigned char skip, bool finite)
  {
    if (this->GetNumberOfComponents() != 1 || this->GetNumberOfTuples() == 0)
    {
      return finite ? this->ArrayT::ComputeFiniteScalarRange(ranges, ghosts, skip)
                    : this->ArrayT::ComputeScalarRange(ranges, ghosts, skip);
    }
    const paraviz::ValueRange<ValueType> r = paraviz::RangeOfValues<ValueType>(
      this->GetPointer(0), this->GetNumberOfTuples(), ghosts, ghosts ? skip : 0, finite,
      vtkTypeTraits<ValueType>::Max(), vtkTypeTraits<ValueType>::Min());
    ranges[0] = static_cast<double>(r.Min);
    ranges[1] = static_cast<double>(r.Max);
    return true;
  }

  vtkParaVizRangeArray(const vtkParaVizRangeArray&) = delete;
  void operator=(const vtkParaVizRangeArray&) = delete;
};

namespace paraviz
{
/**
 * A new, empty array of VTK data type `dataType` (VTK_DOUBLE, VTK_ID_TYPE, ...): the
 * vtkParaVizRangeArray of the class vtkDataArray::CreateDataArray makes for that type (a
 * vtkIdTypeArray for VTK_ID_TYPE, a vtkTypeInt64Array for VTK_LONG_LONG, ...), or what
 * CreateDataArray returns for a type without one (VTK_BIT: a vtkBitArray).
 */
vtkSmartPointer<vtkDataArray> NewRangeArray(int dataType);

/// Whether `array` is one of the arrays NewRangeArray makes (false for null).
bool IsRangeArray(vtkAbstractArray* array);

/// The same, typed: NewRangeArrayOf<vtkIntArray>() is a vtkIntArray.
template <class ArrayT>
vtkSmartPointer<ArrayT> NewRangeArrayOf()
{
  return vtkSmartPointer<ArrayT>::Take(vtkParaVizRangeArray<ArrayT>::New());
}
} // namespace paraviz

#endif
