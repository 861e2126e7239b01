// ParaViz: the index of an XYZ or extended XYZ file, free of VTK and MPI (namespace
// paraviz::xyz).
//
// The frames of a file (a count line, a comment line with the extended XYZ keys Lattice=,
// Properties=, Time=, then the atom lines): their properties and the columns they span, the
// lattice cell, the time, where their atom lines are, and the species of the whole file, from one
// pass over every line (IndexXYZ) that checks each atom line's columns, with the errors and
// warnings of a damaged file ("file:line: what"). vtkParaVizXYZReader (VTKModule/IO) parses the
// atom lines into VTK arrays; unit tests: Testing/Data/TestXYZIndex.cxx.
#ifndef paraviz_XYZIndex_h
#define paraviz_XYZIndex_h

#include "AtomText.h"

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace paraviz
{
namespace xyz
{
/// One property of the Properties= key (or of the implied plain-XYZ layout).
struct Property
{
  std::string Name;
  char Type;      // 'S', 'R', 'I', 'L'
  int Columns;    // tokens it spans
  int FirstToken; // index of its first token on an atom line
  enum Use
  {
    Positions,
    Species,
    Numeric,
    Skipped
  } Role = Numeric;
};

/// One frame: its count and comment lines, the columns of its atom lines, its cell and time.
struct Frame
{
  long long CountLine = 0;
  long long NumberOfAtoms = -1; // -1 until the count line is read
  std::string Comment;
  bool Extended = false;
  std::vector<Property> Properties;
  int TokensPerLine = 0;
  bool HaveLattice = false;
  double Lattice[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  double Cell[12] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 }; // origin 0, then the three vectors

  double Domain[6] = { 0, 0, 0, 0, 0, 0 }; // bounding box of the lattice cell
  bool HaveTime = false;
  double Time = 0;
  text::LineIndex Atoms; // the atom lines
  std::string Error;     // not empty: a malformed frame ("file:line: what")
};

/// The species and the types they get (1, 2, ... in order of first appearance in the file).
struct SpeciesTable
{
  std::vector<std::string> Symbols;
  std::unordered_map<std::string, int> Type;

  void Add(const std::string& symbol)
  {
    if (!this->Type.count(symbol))
    {
      this->Symbols.push_back(symbol);
      this->Type[symbol] = static_cast<int>(this->Symbols.size());
    }
  }
};

/// The Time= values when every frame has one and they increase, else the frame indices.
std::vector<double> TimesOf(const std::vector<Frame>& frames);

/// Parses token `t` of a property of type R, I or L; `expected` names what it should be.
bool ParseValue(const text::Token& t, char type, double& dv, long long& iv, const char*& expected);

/// The index for another rank: packs the frames and the species, or replaces them by packed ones.
void TransferIndex(text::Packer& p, const std::vector<Frame>& frames, const SpeciesTable& species);
void TransferIndex(text::Unpacker& u, std::vector<Frame>& frames, SpeciesTable& species);

using text::IndexMessages;

/**
 * Reads every line of `file` and records its frames and species. A malformed frame is kept with
 * its Frame::Error and the pass goes on after its atom lines (or stops, when its count line is
 * what is wrong); a frame that the end of the file cuts off is dropped with a warning. False
 * with `messages.Error` when no frame can be kept.
 */
bool IndexXYZ(const std::string& file, std::vector<Frame>& frames, SpeciesTable& species,
              IndexMessages& messages);

} // namespace xyz
} // namespace paraviz

#endif
