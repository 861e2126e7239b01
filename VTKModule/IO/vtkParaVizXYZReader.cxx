// ParaViz: XYZ / extended XYZ reader (see the header for the format; vtkParaVizAtomReader does
// the parallel read).
#include "vtkParaVizXYZReader.h"

#include "Elements.h"
#include "XYZIndex.h"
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
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkParaVizXYZReader);

namespace
{
using paraviz::text::Token;
using paraviz::xyz::Frame;
using paraviz::xyz::Property;

/// The XYZ format: its index, and how to read one step.
class XYZFormat final : public paraviz::AtomFormat
{
  std::vector<Frame> Frames;
  paraviz::xyz::SpeciesTable Species; // of the whole file

  /// The steps of Frames (a non-orthogonal Lattice as a tilted cell).
  void MakeSteps(std::vector<Step>& steps, std::string& warning) const;

public:
  bool IndexFile(const std::string& file, std::vector<Step>& steps, Messages& messages) override;
  void Pack(paraviz::text::Packer& p) const override;
  bool Unpack(paraviz::text::Unpacker& u, std::vector<Step>& steps) override;
  bool ReadAtoms(const AtomShare& share, vtkPolyData* atoms, std::string& error) const override;
};

/// The arrays of one read: one per numeric property, and type / atomic_number of the species.
struct FrameArrays
{
  std::vector<vtkDataArray*> Properties; // null for positions, species and skipped ones
  vtkIntArray* Type = nullptr;
  vtkIntArray* AtomicNumber = nullptr;
  bool HaveSpecies = false;
};

vtkIntArray* AddIntArray(const char* name, long long count, vtkPolyData* atoms)
{
  vtkSmartPointer<vtkIntArray> a = paraviz::NewRangeArrayOf<vtkIntArray>();
  a->SetName(name);
  a->SetNumberOfTuples(count);
  paraviz::AdviseHugePages(a);
  atoms->GetPointData()->AddArray(a);
  return a;
}

FrameArrays CreateArrays(const Frame& frame, long long count, vtkPolyData* atoms)
{
  FrameArrays arrays;
  arrays.Properties.assign(frame.Properties.size(), nullptr);
  bool numericType = false;
  bool numericZ = false;
  for (size_t p = 0; p < frame.Properties.size(); ++p)
  {
    const Property& prop = frame.Properties[p];
    arrays.HaveSpecies = arrays.HaveSpecies || prop.Role == Property::Species;
    if (prop.Role != Property::Numeric)
    {
      continue;
    }
    numericType = numericType || prop.Name == "type";
    numericZ = numericZ || prop.Name == "atomic_number";
    vtkSmartPointer<vtkDataArray> array;
    if (prop.Type == 'R')
    {
      array = paraviz::NewRangeArrayOf<vtkDoubleArray>();
    }
    else if (prop.Name == "id" && prop.Type == 'I')
    {
      array = paraviz::NewRangeArrayOf<vtkIdTypeArray>();
    }
    else
    {
      array = paraviz::NewRangeArrayOf<vtkIntArray>();
    }
    array->SetName(prop.Name.c_str());
    array->SetNumberOfComponents(prop.Columns);
    array->SetNumberOfTuples(count);
    paraviz::AdviseHugePages(array);
    atoms->GetPointData()->AddArray(array);
    arrays.Properties[p] = array;
  }
  // A numeric property of the same name wins over the species' arrays.
  if (arrays.HaveSpecies && !numericType)
  {
    arrays.Type = AddIntArray("type", count, atoms);
  }
  if (arrays.HaveSpecies && !numericZ)
  {
    arrays.AtomicNumber = AddIntArray("atomic_number", count, atoms);
  }
  return arrays;
}

/// Stores component c of property `prop` of atom i.
void StoreValue(const Property& prop, vtkDataArray* array, vtkPoints* points, vtkIdType i, int c,
                double dv, long long iv)
{
  if (prop.Role == Property::Positions)
  {
    points->GetData()->SetComponent(i, c, dv);
  }
  else if (prop.Type == 'I' && prop.Name == "id")
  {
    static_cast<vtkIdTypeArray*>(array)->SetTypedComponent(i, c, static_cast<vtkIdType>(iv));
  }
  else if (prop.Type == 'I')
  {
    static_cast<vtkIntArray*>(array)->SetTypedComponent(i, c, static_cast<int>(iv));
  }
  else
  {
    array->SetComponent(i, c, dv);
  }
}

/// "column 3 ('pos[1]'): expected a number, found 'x'"
std::string ValueError(const Property& prop, int c, const char* expected, const Token& t)
{
  return "column " + std::to_string(prop.FirstToken + c + 1) + " ('" + prop.Name +
    (prop.Columns > 1 ? "[" + std::to_string(c) + "]" : std::string()) + "'): expected " +
    expected + ", found " + paraviz::text::Quote(t.Begin, t.Length);
}

/// ParaVizSpecies (the symbols, entry t-1 = type t; when the frame has a species) and Lattice.
void AddXYZFieldData(const Frame& frame, const paraviz::xyz::SpeciesTable* species,
                     vtkFieldData* fd)
{
  if (species)
  {
    vtkNew<vtkStringArray> symbols;
    symbols->SetName("ParaVizSpecies");
    for (const auto& s : species->Symbols)
    {
      symbols->InsertNextValue(s);
    }
    fd->AddArray(symbols);
  }
  if (frame.HaveLattice)
  {
    vtkNew<vtkDoubleArray> lattice;
    lattice->SetName("Lattice");
    lattice->SetNumberOfComponents(9);
    lattice->InsertNextTuple(frame.Lattice);
    fd->AddArray(lattice);
  }
}
} // namespace

//------------------------------------------------------------------------------
bool XYZFormat::IndexFile(const std::string& file, std::vector<Step>& steps, Messages& messages)
{
  const bool indexed = paraviz::xyz::IndexXYZ(file, this->Frames, this->Species, messages);
  if (indexed)
  {
    this->MakeSteps(steps, messages.Warning);
  }
  return indexed;
}

//------------------------------------------------------------------------------
void XYZFormat::MakeSteps(std::vector<Step>& steps, std::string&) const
{
  const std::vector<double> times = paraviz::xyz::TimesOf(this->Frames);
  // The cell: the bounding box of the lattice, if any (the reader adds the atoms' bounds); a
  // non-orthogonal lattice is cut in its fractional coordinates.
  for (size_t f = 0; f < times.size(); ++f)
  {
    const Frame& frame = this->Frames[f];
    const double* domain = frame.HaveLattice ? frame.Domain : nullptr;
    const double* L = frame.Lattice;
    const bool tilted = frame.HaveLattice &&
      (L[1] != 0 || L[2] != 0 || L[3] != 0 || L[5] != 0 || L[6] != 0 || L[7] != 0);
    Step step{ times[f], &frame.Atoms, "frame " + std::to_string(f), domain, frame.Error };
    step.Cell = tilted ? frame.Cell : nullptr;
    steps.push_back(step);
  }
}

//------------------------------------------------------------------------------
void XYZFormat::Pack(paraviz::text::Packer& p) const
{
  paraviz::xyz::TransferIndex(p, this->Frames, this->Species);
}

//------------------------------------------------------------------------------
bool XYZFormat::Unpack(paraviz::text::Unpacker& u, std::vector<Step>& steps)
{
  paraviz::xyz::TransferIndex(u, this->Frames, this->Species);
  std::string warning; // rank 0 reports the warnings
  this->MakeSteps(steps, warning);
  return u.Ok();
}

//------------------------------------------------------------------------------
bool XYZFormat::ReadAtoms(const AtomShare& share, vtkPolyData* atoms, std::string& error) const
{
  const Frame& frame = this->Frames[share.Step];
  const long long count = share.Count;
  vtkPoints* points = atoms->GetPoints();
  paraviz::text::LineReader& lines = share.Lines;
  const std::string& file = share.File;
  const FrameArrays arrays = CreateArrays(frame, count, atoms);
  AddXYZFieldData(frame, arrays.HaveSpecies ? &this->Species : nullptr, atoms->GetFieldData());
  std::vector<int> zOfType(this->Species.Symbols.size() + 1, 0);
  for (size_t s = 0; s < this->Species.Symbols.size(); ++s)
  {
    zOfType[s + 1] = paraviz::text::AtomicNumber(this->Species.Symbols[s]);
  }

  const auto where = [&]() { return file + ":" + std::to_string(lines.GetLineNumber()) + ": "; };
  std::vector<Token> tokens;
  const char* text = nullptr;
  size_t length = 0;
  for (long long i = 0; i < count; ++i)
  {
    if (!lines.Next(text, length) ||
        static_cast<int>(paraviz::text::Tokenize(text, length, tokens)) != frame.TokensPerLine)
    {
      error = where() + "the file changed since it was indexed; reload it";
      return false;
    }
    for (size_t p = 0; p < frame.Properties.size(); ++p)
    {
      const Property& prop = frame.Properties[p];
      if (prop.Role == Property::Species)
      {
        auto it = this->Species.Type.find(tokens[prop.FirstToken].Str());
        if (it == this->Species.Type.end())
        {
          error = where() + "the file changed since it was indexed; reload it";
          return false;
        }
        if (arrays.Type)
        {
          arrays.Type->SetValue(i, it->second);
        }
        if (arrays.AtomicNumber)
        {
          arrays.AtomicNumber->SetValue(i, zOfType[it->second]);
        }
        continue;
      }
      for (int c = 0; prop.Role != Property::Skipped && c < prop.Columns; ++c)
      {
        const Token& t = tokens[prop.FirstToken + c];
        double dv = 0;
        long long iv = 0;
        const char* expected = nullptr;
        if (!paraviz::xyz::ParseValue(t, prop.Type, dv, iv, expected))
        {
          error = where() + ValueError(prop, c, expected, t);
          return false;
        }
        StoreValue(prop, arrays.Properties[p], points, i, c, dv, iv);
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkParaVizXYZReader::vtkParaVizXYZReader()
{
  this->SetFormat(std::unique_ptr<paraviz::AtomFormat>(new XYZFormat));
}

//------------------------------------------------------------------------------
int vtkParaVizXYZReader::CanReadFile(const char* filename)
{
  // The first 64 KiB decide: the count line, the comment and the first atom line.
  std::string head;
  return filename && paraviz::text::ReadHead(filename, 65536, head) &&
      paraviz::text::LooksLikeXYZ(head)
    ? 1
    : 0;
}
