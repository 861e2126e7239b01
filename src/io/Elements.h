// ParaViz: the chemical elements H to U with their covalent radii (namespace paraviz::text),
// the readers' default sphere radii; free of VTK and MPI. Plugin/paraviz/md.py holds the same
// radii (paraviz_element_radii compares them).
#ifndef paraviz_Elements_h
#define paraviz_Elements_h

#include <string>
#include <vector>

namespace paraviz
{
namespace text
{
/// One chemical element.
struct Element
{
  const char* Symbol;
  int AtomicNumber;
  /// Single-bond covalent radius in Angstrom: Cordero et al., "Covalent radii revisited",
  /// Dalton Trans. 2008, 2832-2838 (C: sp3; Mn, Fe, Co: low spin). The ParaViz readers' default
  /// sphere radius; Plugin/paraviz/md.py ELEMENT_RADII holds the same numbers (a test compares).
  double CovalentRadius;
};
/// The elements H (1) to U (92), in order of atomic number.
const std::vector<Element>& Elements();
/// Atomic number of an element symbol (case-insensitive); 0 when it is not an element.
int AtomicNumber(const std::string& symbol);
/// Symbol of atomic number z; nullptr when z is not in the table.
const char* ElementSymbol(int z);
/// Covalent radius of atomic number z (Angstrom); 0 when z is not in the table.
double CovalentRadius(int z);

} // namespace text
} // namespace paraviz

#endif
