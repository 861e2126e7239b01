#include "vtkParaVizRangeArrays.h"

#include <vtkCharArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLongArray.h>
#include <vtkTypeFloat32Array.h>
#include <vtkTypeFloat64Array.h>
#include <vtkTypeInt16Array.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeInt8Array.h>
#include <vtkTypeUInt16Array.h>
#include <vtkTypeUInt32Array.h>
#include <vtkTypeUInt64Array.h>
#include <vtkTypeUInt8Array.h>
#include <vtkUnsignedLongArray.h>

// The classes are those of vtkDataArray::CreateDataArray (VTK 9.2: the fixed-size classes,
// vtkTypeFloat64Array for VTK_DOUBLE, ..., except for VTK_ID_TYPE, VTK_CHAR, VTK_LONG and
// VTK_UNSIGNED_LONG), and those the readers make directly (vtkDoubleArray, vtkFloatArray,
// vtkIntArray, vtkUnsignedCharArray).
namespace
{
template <class... ArrayT>
bool IsOneOf(vtkAbstractArray* array)
{
  return (... || (dynamic_cast<vtkParaVizRangeArray<ArrayT>*>(array) != nullptr));
}
} // namespace

//------------------------------------------------------------------------------
bool paraviz::IsRangeArray(vtkAbstractArray* array)
{
  return IsOneOf<vtkTypeFloat64Array, vtkTypeFloat32Array, vtkIdTypeArray, vtkTypeInt64Array,
                 vtkTypeUInt64Array, vtkLongArray, vtkUnsignedLongArray, vtkTypeInt32Array,
                 vtkTypeUInt32Array, vtkTypeInt16Array, vtkTypeUInt16Array, vtkCharArray,
                 vtkTypeInt8Array, vtkTypeUInt8Array, vtkDoubleArray, vtkFloatArray, vtkIntArray,
                 vtkUnsignedCharArray>(array);
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> paraviz::NewRangeArray(int dataType)
{
  switch (dataType)
  {
    case VTK_DOUBLE:
      return NewRangeArrayOf<vtkTypeFloat64Array>();
    case VTK_FLOAT:
      return NewRangeArrayOf<vtkTypeFloat32Array>();
    case VTK_ID_TYPE:
      return NewRangeArrayOf<vtkIdTypeArray>();
    case VTK_LONG_LONG:
      return NewRangeArrayOf<vtkTypeInt64Array>();
    case VTK_UNSIGNED_LONG_LONG:
      return NewRangeArrayOf<vtkTypeUInt64Array>();
    case VTK_LONG:
      return NewRangeArrayOf<vtkLongArray>();
    case VTK_UNSIGNED_LONG:
      return NewRangeArrayOf<vtkUnsignedLongArray>();
    case VTK_INT:
      return NewRangeArrayOf<vtkTypeInt32Array>();
    case VTK_UNSIGNED_INT:
      return NewRangeArrayOf<vtkTypeUInt32Array>();
    case VTK_SHORT:
      return NewRangeArrayOf<vtkTypeInt16Array>();
    case VTK_UNSIGNED_SHORT:
      return NewRangeArrayOf<vtkTypeUInt16Array>();
    case VTK_CHAR:
      return NewRangeArrayOf<vtkCharArray>();
    case VTK_SIGNED_CHAR:
      return NewRangeArrayOf<vtkTypeInt8Array>();
    case VTK_UNSIGNED_CHAR:
      return NewRangeArrayOf<vtkTypeUInt8Array>();
    default:
      return vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(dataType));
  }
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPoints> paraviz::NewRangePoints(int dataType, vtkIdType n)
{
  vtkSmartPointer<vtkDataArray> coordinates = paraviz::NewRangeArray(dataType);
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  return points;
}
