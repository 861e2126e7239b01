// ParaViz: LAMMPS text dump reader (see the header for the format; vtkParaVizAtomReader does
// the parallel read).
#include "vtkParaVizLAMMPSReader.h"

#include "Elements.h"
#include "LAMMPSDump.h"
#include "vtkParaVizAtomFormat.h"
#include "vtkParaVizHugePages.h"
#include "vtkParaVizRangeArrays.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkParaVizLAMMPSReader);

namespace
{
using paraviz::lammps::Frame;
using paraviz::lammps::Role;
using paraviz::text::Token;

/// The LAMMPS format: its index, and how to read one step.
class LAMMPSFormat final : public paraviz::AtomFormat
{
  std::vector<Frame> Frames; // the blocks, in file order

  /// The steps of Frames (and the warnings about their times and cells).
  void MakeSteps(std::vector<Step>& steps, std::string& warning) const;

public:
  bool IndexFile(const std::string& file, std::vector<Step>& steps, Messages& messages) override;
  std::string ScanMark() const override { return "ITEM:"; }
  bool IndexFromScan(const std::string& file, const paraviz::text::FileLines& lines,
                     std::vector<Step>& steps, Messages& messages) override;
  void Pack(paraviz::text::Packer& p) const override;
  bool Unpack(paraviz::text::Unpacker& u, std::vector<Step>& steps) override;
  bool ReadAtoms(const AtomShare& share, vtkPolyData* atoms, std::string& error) const override;
};

/// One array per non-position column of `frame`, `count` tuples, added to `atoms`; null for
/// the position columns.
std::vector<vtkDataArray*> CreateColumnArrays(const Frame& frame, const std::vector<Role>& roles,
                                              long long count, vtkPolyData* atoms)
{
  std::vector<vtkDataArray*> arrays(frame.Columns.size(), nullptr);
  for (size_t c = 0; c < frame.Columns.size(); ++c)
  {
    vtkSmartPointer<vtkDataArray> array;
    switch (roles[c])
    {
      case Role::PosX:
      case Role::PosY:
      case Role::PosZ:
        continue;
      case Role::IdArray:
        array = paraviz::NewRangeArrayOf<vtkIdTypeArray>();
        break;
      case Role::IntArray:
      case Role::ElementArray:
        array = paraviz::NewRangeArrayOf<vtkIntArray>();
        break;
      case Role::DoubleArray:
        array = paraviz::NewRangeArrayOf<vtkDoubleArray>();
        break;
    }
    array->SetName(frame.Columns[c].c_str());
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(count);
    paraviz::AdviseHugePages(array);
    atoms->GetPointData()->AddArray(array);
    arrays[c] = array;
  }
  return arrays;
}

/**
 * Parses the tokens of atom `i` into its column arrays and `pos`. Returns the index of the first
 * malformed column (-1 when all are good) and what it should have held in `expected`.
 */
int ParseAtomColumns(const std::vector<Role>& roles, const std::vector<Token>& tokens,
                     const std::vector<vtkDataArray*>& arrays, vtkIdType i, double pos[3],
                     const char*& expected)
{
  for (size_t c = 0; c < roles.size(); ++c)
  {
    const Role role = roles[c];
    const Token& t = tokens[c];
    const int bad = static_cast<int>(c);
    if (role == Role::IdArray || role == Role::IntArray)
    {
      long long v;
      if (!paraviz::text::ParseInteger(t, v))
      {
        expected = "an integer";
        return bad;
      }
      if (role == Role::IdArray)
      {
        static_cast<vtkIdTypeArray*>(arrays[c])->SetValue(i, static_cast<vtkIdType>(v));
      }
      else
      {
        static_cast<vtkIntArray*>(arrays[c])->SetValue(i, static_cast<int>(v));
      }
      continue;
    }
    if (role == Role::ElementArray)
    {
      const int z = paraviz::text::AtomicNumber(t.Str());
      if (z == 0)
      {
        expected = "an element symbol";
        return bad;
      }
      static_cast<vtkIntArray*>(arrays[c])->SetValue(i, z);
      continue;
    }
    double v;
    if (!paraviz::text::ParseDouble(t, v))
    {
      expected = "a number";
      return bad;
    }
    if (role == Role::DoubleArray)
    {
      static_cast<vtkDoubleArray*>(arrays[c])->SetValue(i, v);
    }
    else
    {
      pos[static_cast<int>(role) - static_cast<int>(Role::PosX)] = v;
    }
  }
  return -1;
}

/// LAMMPSTimestep, LAMMPSBox, LAMMPSTilt, LAMMPSBoundary.
void AddLAMMPSFieldData(const Frame& frame, vtkFieldData* fd)
{
  vtkNew<vtkDoubleArray> timestep;
  timestep->SetName("LAMMPSTimestep");
  timestep->InsertNextValue(static_cast<double>(frame.Timestep));
  fd->AddArray(timestep);
  vtkNew<vtkDoubleArray> box;
  box->SetName("LAMMPSBox");
  for (double v : frame.Box)
  {
    box->InsertNextValue(v);
  }
  fd->AddArray(box);
  vtkNew<vtkDoubleArray> tilt;
  tilt->SetName("LAMMPSTilt");
  for (double v : frame.Tilt)
  {
    tilt->InsertNextValue(v);
  }
  fd->AddArray(tilt);
  vtkNew<vtkStringArray> boundary;
  boundary->SetName("LAMMPSBoundary");
  boundary->InsertNextValue(frame.Boundary);
  fd->AddArray(boundary);
}
} // namespace

//------------------------------------------------------------------------------
bool LAMMPSFormat::IndexFile(const std::string& file, std::vector<Step>& steps, Messages& messages)
{
  const bool indexed = paraviz::lammps::IndexDump(file, this->Frames, messages);
  if (indexed)
  {
    this->MakeSteps(steps, messages.Warning);
  }
  return indexed;
}

//------------------------------------------------------------------------------
bool LAMMPSFormat::IndexFromScan(const std::string& file, const paraviz::text::FileLines& lines,
                                 std::vector<Step>& steps, Messages& messages)
{
  const bool indexed = paraviz::lammps::IndexDumpFromScan(file, lines, this->Frames, messages);
  if (indexed)
  {
    this->MakeSteps(steps, messages.Warning);
  }
  return indexed;
}

//------------------------------------------------------------------------------
void LAMMPSFormat::Pack(paraviz::text::Packer& p) const
{
  paraviz::lammps::TransferFrames(p, this->Frames);
}

//------------------------------------------------------------------------------
bool LAMMPSFormat::Unpack(paraviz::text::Unpacker& u, std::vector<Step>& steps)
{
  paraviz::lammps::TransferFrames(u, this->Frames);
  std::string warning; // rank 0 reports the warnings
  this->MakeSteps(steps, warning);
  return u.Ok();
}

//------------------------------------------------------------------------------
void LAMMPSFormat::MakeSteps(std::vector<Step>& steps, std::string& warning) const
{
  const std::vector<double> times = paraviz::lammps::TimesOf(this->Frames, warning);
  for (size_t f = 0; f < times.size(); ++f)
  {
    const Frame& frame = this->Frames[f];
    const bool tilted =
      frame.Triclinic && (frame.Tilt[0] != 0 || frame.Tilt[1] != 0 || frame.Tilt[2] != 0);
    Step step{ times[f], &frame.Atoms, "timestep " + std::to_string(frame.Timestep), frame.Bounds };
    step.Cell = tilted ? frame.Cell : nullptr;
    step.Error = frame.Error;
    steps.push_back(step);
  }
}

//------------------------------------------------------------------------------
bool LAMMPSFormat::ReadAtoms(const AtomShare& share, vtkPolyData* atoms, std::string& error) const
{
  const std::string& file = share.File;
  const long long count = share.Count;
  paraviz::text::LineReader& lines = share.Lines;
  const Frame& frame = this->Frames[share.Step];
  std::vector<Role> roles;
  paraviz::lammps::PositionMode mode = paraviz::lammps::PositionMode::Plain;
  std::string positionNames;
  paraviz::lammps::PlanColumns(frame.Columns, roles, mode, positionNames);
  vtkPoints* points = atoms->GetPoints();
  const std::vector<vtkDataArray*> arrays = CreateColumnArrays(frame, roles, count, atoms);
  AddLAMMPSFieldData(frame, atoms->GetFieldData());

  std::vector<Token> tokens;
  tokens.reserve(frame.Columns.size());
  const char* text = nullptr;
  size_t length = 0;
  for (long long i = 0; i < count; ++i)
  {
    if (!lines.Next(text, length))
    {
      error = file + ": the file changed since it was indexed; reload it";
      return false;
    }
    const auto where = [&]() { return file + ":" + std::to_string(lines.GetLineNumber()) + ": "; };
    if (paraviz::text::Tokenize(text, length, tokens) != frame.Columns.size())
    {
      error = where() + paraviz::lammps::ColumnCountError(frame, tokens.size(), text, length);
      return false;
    }
    double pos[3] = { 0, 0, 0 };
    const char* expected = nullptr;
    const int bad = ParseAtomColumns(roles, tokens, arrays, i, pos, expected);
    if (bad >= 0)
    {
      const Token& t = tokens[bad];
      error = where() + "column '" + frame.Columns[bad] + "' (" + paraviz::text::Ordinal(bad) +
        "): expected " + expected + ", found " + paraviz::text::Quote(t.Begin, t.Length);
      return false;
    }
    if (mode == paraviz::lammps::PositionMode::Scaled)
    {
      paraviz::lammps::Unscale(frame, pos);
    }
    points->SetPoint(i, pos);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkParaVizLAMMPSReader::vtkParaVizLAMMPSReader()
{
  this->SetFormat(std::unique_ptr<paraviz::AtomFormat>(new LAMMPSFormat));
}

//------------------------------------------------------------------------------
int vtkParaVizLAMMPSReader::CanReadFile(const char* filename)
{
  return FirstLineLooksRight(filename, paraviz::lammps::IsItemLine);
}
