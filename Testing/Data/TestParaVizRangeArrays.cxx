// Unit tests of vtkParaVizRangeArrays.h: the one-pass ranges equal VTK's own, bit for bit, for
// every numeric type, with and without ghost flags and for every flag mask, on values that reach
// the corners of VTK's definitions (NaN, infinities, signed zeros, values beyond VTK's starting
// minimum 1e299, all tuples skipped, no tuples, several components); the arrays are the VTK
// classes they stand for.
#include "vtkParaVizRangeArrays.h"

#include <vtkCharArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkSignedCharArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkUnsignedLongLongArray.h>
#include <vtkUnsignedShortArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
/// Bitwise equality of two doubles (NaN payloads and the sign of zero included).
bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

/// Values of `type` for a test array: random in a range of the type, with specials mixed in.
std::vector<double> TestValues(int type, int n, std::mt19937& rng, bool specials)
{
  std::vector<double> v(n);
  const bool real = type == VTK_DOUBLE || type == VTK_FLOAT;
  std::uniform_real_distribution<double> u(-100, 100);
  for (int i = 0; i < n; ++i)
  {
    v[i] = real ? u(rng) : std::floor(u(rng));
    if (type == VTK_UNSIGNED_CHAR || type == VTK_UNSIGNED_SHORT || type == VTK_UNSIGNED_INT ||
        type == VTK_UNSIGNED_LONG_LONG)
    {
      v[i] = std::fabs(v[i]);
    }
  }
  if (specials && real && n >= 8)
  {
    const double inf = std::numeric_limits<double>::infinity();
    const double big = type == VTK_DOUBLE ? 1e300 : 3e38; // beyond VTK's starting min / max
    const double specialValues[] = { std::nan(""), inf, -inf, 0.0, -0.0, big, -big, std::nan("") };
    for (double s : specialValues)
    {
      v[std::uniform_int_distribution<int>(0, n - 1)(rng)] = s;
    }
  }
  return v;
}

/// The ranges ParaView's data information asks for, through a fresh point data holding `array`
/// and, when given, the ghost flags: per component and the magnitude (-1), range and finite range.
std::vector<double> RangesThroughFieldData(vtkDataArray* array,
                                           const std::vector<unsigned char>* flags,
                                           unsigned char skip)
{
  vtkNew<vtkPointData> pd;
  pd->AddArray(array);
  if (flags)
  {
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    ghosts->SetNumberOfTuples(static_cast<vtkIdType>(flags->size()));
    for (size_t i = 0; i < flags->size(); ++i)
    {
      ghosts->SetValue(static_cast<vtkIdType>(i), (*flags)[i]);
    }
    pd->AddArray(ghosts);
  }
  pd->SetGhostsToSkip(skip);
  std::vector<double> out;
  for (int comp = -1; comp < array->GetNumberOfComponents(); ++comp)
  {
    double r[2] = { 0, 0 };
    double f[2] = { 0, 0 };
    const bool ok = pd->GetRange(0, r, comp);
    const bool okFinite = pd->GetFiniteRange(0, f, comp);
    out.insert(out.end(), { r[0], r[1], f[0], f[1], ok ? 1.0 : 0.0, okFinite ? 1.0 : 0.0 });
  }
  return out;
}

/// The ranges an array keeps for itself (vtkDataArray::GetRange / GetFiniteRange, no ghosts:
/// what ParaView's data information asks the points for), per component and the magnitude.
std::vector<double> RangesOfArray(vtkDataArray* array)
{
  std::vector<double> out;
  for (int comp = -1; comp < array->GetNumberOfComponents(); ++comp)
  {
    double r[2] = { 0, 0 };
    double f[2] = { 0, 0 };
    array->GetRange(r, comp);
    array->GetFiniteRange(f, comp);
    out.insert(out.end(), { r[0], r[1], f[0], f[1] });
  }
  return out;
}

/// An array of `type` holding `values` (tuples of `components`): the VTK class or the ParaViz one.
vtkSmartPointer<vtkDataArray> MakeArray(int type, bool ranged, int components,
                                        const std::vector<double>& values)
{
  vtkSmartPointer<vtkDataArray> a = ranged
    ? paraviz::NewRangeArray(type)
    : vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
  a->SetName("a");
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()) / components);
  for (size_t i = 0; i < values.size(); ++i)
  {
    a->SetVariantValue(static_cast<vtkIdType>(i), vtkVariant(values[i]));
  }
  return a;
}

const int Types[] = {
  VTK_DOUBLE,      VTK_FLOAT,        VTK_ID_TYPE, VTK_LONG_LONG,      VTK_UNSIGNED_LONG_LONG,
  VTK_INT,         VTK_UNSIGNED_INT, VTK_SHORT,   VTK_UNSIGNED_SHORT, VTK_CHAR,
  VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR
};

void ExpectSameRanges(int type, int components, int tuples, bool specials, bool withFlags,
                      unsigned char flagMax, unsigned char skip, std::mt19937& rng)
{
  const std::vector<double> values = TestValues(type, tuples * components, rng, specials);
  std::vector<unsigned char> flags(tuples);
  for (auto& f : flags)
  {
    f = static_cast<unsigned char>(std::uniform_int_distribution<int>(0, flagMax)(rng));
  }
  const std::vector<double> vtk = RangesThroughFieldData(MakeArray(type, false, components, values),
                                                         withFlags ? &flags : nullptr, skip);
  const std::vector<double> ours = RangesThroughFieldData(MakeArray(type, true, components, values),
                                                          withFlags ? &flags : nullptr, skip);
  ASSERT_EQ(vtk.size(), ours.size());
  for (size_t i = 0; i < vtk.size(); ++i)
  {
    EXPECT_TRUE(SameBits(vtk[i], ours[i]))
      << vtkImageScalarTypeNameMacro(type) << " components " << components << " tuples " << tuples
      << " flags " << withFlags << " max flag " << int(flagMax) << " skip " << int(skip)
      << " entry " << i << ": VTK " << vtk[i] << ", ParaViz " << ours[i];
  }
  const std::vector<double> vtkOwn = RangesOfArray(MakeArray(type, false, components, values));
  const std::vector<double> ourOwn = RangesOfArray(MakeArray(type, true, components, values));
  ASSERT_EQ(vtkOwn.size(), ourOwn.size());
  for (size_t i = 0; i < vtkOwn.size(); ++i)
  {
    EXPECT_TRUE(SameBits(vtkOwn[i], ourOwn[i]))
      << vtkImageScalarTypeNameMacro(type) << " components " << components << " tuples " << tuples
      << " (the array's own ranges) entry " << i << ": VTK " << vtkOwn[i] << ", ParaViz "
      << ourOwn[i];
  }
}
} // namespace

TEST(ParaVizRangeArrays, SameRangesAsVTK)
{
  std::mt19937 rng(7);
  for (int type : Types)
  {
    for (unsigned char skip : { 0, 1, 2, 3, 0xff })
    {
      for (bool withFlags : { false, true })
      {
        ExpectSameRanges(type, 1, 1000, true, withFlags, 3, skip, rng);
        ExpectSameRanges(type, 1, 1000, false, withFlags, 7, skip, rng);
        ExpectSameRanges(type, 1, 1, true, withFlags, 2, skip, rng);
      }
    }
  }
}

TEST(ParaVizRangeArrays, SameRangesWhenNothingCounts)
{
  std::mt19937 rng(11);
  for (int type : Types)
  {
    // Every tuple flagged and skipped: VTK's starting values, kept as they are.
    ExpectSameRanges(type, 1, 50, true, true, 0, 0, rng);
    std::vector<double> values(20, 1.0);
    std::vector<unsigned char> all(20, 2);
    const auto vtk = RangesThroughFieldData(MakeArray(type, false, 1, values), &all, 2);
    const auto ours = RangesThroughFieldData(MakeArray(type, true, 1, values), &all, 2);
    ASSERT_EQ(vtk.size(), ours.size());
    for (size_t i = 0; i < vtk.size(); ++i)
    {
      EXPECT_TRUE(SameBits(vtk[i], ours[i])) << vtkImageScalarTypeNameMacro(type) << " " << i;
    }
    // No tuples at all (VTK's own code: false and its starting values).
    ExpectSameRanges(type, 1, 0, false, true, 1, 2, rng);
    ExpectSameRanges(type, 1, 0, false, false, 1, 2, rng);
  }
  // Only NaN and infinities: the range has the infinities, the finite range nothing.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> odd = { std::nan(""), inf, -inf, std::nan("") };
  for (int type : { VTK_DOUBLE, VTK_FLOAT })
  {
    const auto vtk = RangesThroughFieldData(MakeArray(type, false, 1, odd), nullptr, 0);
    const auto ours = RangesThroughFieldData(MakeArray(type, true, 1, odd), nullptr, 0);
    for (size_t i = 0; i < vtk.size(); ++i)
    {
      EXPECT_TRUE(SameBits(vtk[i], ours[i])) << vtkImageScalarTypeNameMacro(type) << " " << i;
    }
  }
}

TEST(ParaVizRangeArrays, SeveralComponents)
{
  // Points (3 components, what the data information ranges without ghosts, and the magnitude),
  // other tuple sizes, and one beyond the one-pass code's 16 (VTK's own code).
  std::mt19937 rng(3);
  for (int type : Types)
  {
    for (int components : { 2, 3, 4, 9, 20 })
    {
      for (unsigned char skip : { 0, 2, 0xff })
      {
        ExpectSameRanges(type, components, 300, true, true, 3, skip, rng);
        ExpectSameRanges(type, components, 300, false, true, 3, skip, rng);
      }
      ExpectSameRanges(type, components, 300, true, false, 3, 2, rng);
      ExpectSameRanges(type, components, 1, true, true, 2, 2, rng);
      ExpectSameRanges(type, components, 40, true, true, 0, 0, rng); // every tuple skipped
    }
  }
  // Magnitudes whose squares overflow (finite components, an infinite sum of squares).
  const std::vector<double> huge = { 1e200, 0, 0, 1, 2, 3, -1e300, 1e300, 5 };
  const auto vtk = RangesOfArray(MakeArray(VTK_DOUBLE, false, 3, huge));
  const auto ours = RangesOfArray(MakeArray(VTK_DOUBLE, true, 3, huge));
  for (size_t i = 0; i < vtk.size(); ++i)
  {
    EXPECT_TRUE(SameBits(vtk[i], ours[i]))
      << "huge magnitudes, entry " << i << ": VTK " << vtk[i] << ", ParaViz " << ours[i];
  }
}

TEST(ParaVizRangeArrays, AreTheVTKClasses)
{
  for (int type : Types)
  {
    vtkSmartPointer<vtkDataArray> ranged = paraviz::NewRangeArray(type);
    vtkSmartPointer<vtkDataArray> plain =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
    ASSERT_NE(ranged, nullptr);
    EXPECT_EQ(ranged->GetDataType(), type);
    EXPECT_TRUE(ranged->IsA(plain->GetClassName())) << plain->GetClassName();
    EXPECT_EQ(ranged->GetArrayType(), plain->GetArrayType());
    EXPECT_TRUE(paraviz::IsRangeArray(ranged)) << plain->GetClassName();
    EXPECT_FALSE(paraviz::IsRangeArray(plain)) << plain->GetClassName();
    // What ParaView's filters make from it (NewInstance) ranges in one pass too.
    vtkSmartPointer<vtkDataArray> copy = vtkSmartPointer<vtkDataArray>::Take(ranged->NewInstance());
    EXPECT_TRUE(paraviz::IsRangeArray(copy)) << plain->GetClassName();
  }
  EXPECT_NE(vtkDoubleArray::SafeDownCast(paraviz::NewRangeArray(VTK_DOUBLE)), nullptr);
  EXPECT_NE(vtkIdTypeArray::SafeDownCast(paraviz::NewRangeArray(VTK_ID_TYPE)), nullptr);
  EXPECT_NE(vtkLongLongArray::SafeDownCast(paraviz::NewRangeArray(VTK_LONG_LONG)), nullptr);
  // A type without a ParaViz class: VTK's own.
  vtkSmartPointer<vtkDataArray> bits = paraviz::NewRangeArray(VTK_BIT);
  ASSERT_NE(bits, nullptr);
  EXPECT_EQ(bits->GetDataType(), VTK_BIT);
  EXPECT_FALSE(paraviz::IsRangeArray(bits));
}
