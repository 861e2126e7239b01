// ParaViz: VTK's numeric arrays whose ranges (skipping ghosts or not) take one branch-free pass
// (src/ValueRange.h) instead of VTK 9.2's element-by-element dispatch (an order of magnitude
// faster).
//
// ParaView computes the range and the finite range of every array of a dataset for its data
// information, per component and of the magnitude (vtkFieldData::GetRange for point arrays,
// which hands the ghost flags to the array's ComputeScalarRange / ComputeVectorRange and their
// finite forms; vtkDataArray::GetRange for the points), and again for each shallow copy on the
// way to the view; for 16.7 M atoms on 4 ranks that was seconds of the first image. The readers
// and the point exchange make their arrays and points with paraviz::NewRangeArray and
// NewRangePoints, so every shallow copy downstream (the same array objects) and every
// NewInstance of them keeps the fast ranges.
//
// vtkParaVizRangeArray<vtkDoubleArray> is a vtkDoubleArray (IsA, SafeDownCast, array dispatch and
// the Python wrapping see the VTK class); only the range methods differ, for arrays of 1 to 16
// components with tuples: the same values as VTK's bit for bit (TestParaVizRangeArrays compares
// them with the VTK class on NaN, infinities, signed zeros, overflowing magnitudes, ghosts and
// every flag mask). Other arrays (no tuples, more components) use VTK's own code.
#ifndef vtkParaVizRangeArrays_h
#define vtkParaVizRangeArrays_h

#include "ValueRange.h"

#include <vtkDataArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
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

  bool ComputeScalarRange(double* ranges) override
  {
    return this->OnePassRange(ranges, nullptr, 0, false);
  }
  bool ComputeScalarRange(double* ranges, const unsigned char* ghosts,
                          unsigned char ghostsToSkip) override
  {
    return this->OnePassRange(ranges, ghosts, ghostsToSkip, false);
  }
  bool ComputeFiniteScalarRange(double* ranges) override
  {
    return this->OnePassRange(ranges, nullptr, 0, true);
  }
  bool ComputeFiniteScalarRange(double* ranges, const unsigned char* ghosts,
                                unsigned char ghostsToSkip) override
  {
    return this->OnePassRange(ranges, ghosts, ghostsToSkip, true);
  }
  bool ComputeVectorRange(double range[2]) override
  {
    return this->OnePassMagnitudes(range, nullptr, 0, false);
  }
  bool ComputeVectorRange(double range[2], const unsigned char* ghosts,
                          unsigned char ghostsToSkip) override
  {
    return this->OnePassMagnitudes(range, ghosts, ghostsToSkip, false);
  }
  bool ComputeFiniteVectorRange(double range[2]) override
  {
    return this->OnePassMagnitudes(range, nullptr, 0, true);
  }
  bool ComputeFiniteVectorRange(double range[2], const unsigned char* ghosts,
                                unsigned char ghostsToSkip) override
  {
    return this->OnePassMagnitudes(range, ghosts, ghostsToSkip, true);
  }

private:
  using ValueType = typename ArrayT::ValueType;
  static constexpr int MaxComponents = 16; ///< more: VTK's own code

  /// Tuples of 1..MaxComponents components: one pass; anything else: VTK's own code.
  bool UsesOnePass()
  {
    const int nc = this->GetNumberOfComponents();
    return nc >= 1 && nc <= MaxComponents && this->GetNumberOfTuples() > 0;
  }

  bool OnePassRange(double* ranges, const unsigned char* ghosts, unsigned char skip, bool finite)
  {
    if (!this->UsesOnePass())
    {
      // (VTK's one-argument forms call the three-argument ones: those are VTK's own code.)
      return finite ? this->ArrayT::ComputeFiniteScalarRange(ranges, ghosts, skip)
                    : this->ArrayT::ComputeScalarRange(ranges, ghosts, skip);
    }
    const int nc = this->GetNumberOfComponents();
    paraviz::ValueRange<ValueType> r[MaxComponents];
    paraviz::RangeOfComponents<ValueType>(
      this->GetPointer(0), this->GetNumberOfTuples(), nc, ghosts, ghosts ? skip : 0, finite,
      vtkTypeTraits<ValueType>::Max(), vtkTypeTraits<ValueType>::Min(), r);
    for (int c = 0; c < nc; ++c)
    {
      ranges[2 * c] = static_cast<double>(r[c].Min);
      ranges[2 * c + 1] = static_cast<double>(r[c].Max);
    }
    return true;
  }

  bool OnePassMagnitudes(double range[2], const unsigned char* ghosts, unsigned char skip,
                         bool finite)
  {
    if (!this->UsesOnePass())
    {
      return finite ? this->ArrayT::ComputeFiniteVectorRange(range, ghosts, skip)
                    : this->ArrayT::ComputeVectorRange(range, ghosts, skip);
    }
    const paraviz::ValueRange<double> r = paraviz::RangeOfMagnitudes<ValueType>(
      this->GetPointer(0), this->GetNumberOfTuples(), this->GetNumberOfComponents(), ghosts,
      ghosts ? skip : 0, finite, vtkTypeTraits<double>::Max(), vtkTypeTraits<double>::Min());
    range[0] = r.Min;
    range[1] = r.Max;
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

/**
 * New points of `n` tuples (uninitialised) whose coordinates are the NewRangeArray of
 * `dataType` (VTK_FLOAT or VTK_DOUBLE): their bounds and the ranges ParaView's data
 * information asks of them (each coordinate and the magnitude) take one pass.
 */
vtkSmartPointer<vtkPoints> NewRangePoints(int dataType, vtkIdType n);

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
