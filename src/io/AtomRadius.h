// ParaViz: the sphere radius of every atom, as the readers give it (namespace paraviz::radius;
// no VTK, no MPI).
//
// The user's rules are three reader properties:
// - TypeElements, e.g. "1:Al 2:O": the element of each atom type (LAMMPS types);
// - TypeRadii, e.g. "1:1.2 2:0.7" (by type) or "O:0.7" (by element symbol), or both mixed;
// - RadiusScale: multiplies every radius.
// An atom's radius, first rule that applies, times RadiusScale:
//   1. TypeRadii's entry for the atom's type;
//   2. the file's own `radius` column;
//   3. its element's radius: TypeRadii's entry for the symbol, else the covalent radius of the
//      element table (Elements.h). The element comes from the file (an `element` or
//      `atomic_number` column, the XYZ species), else from TypeElements by type;
//   4. DefaultRadius.
// Pairs in the strings are separated by blanks, commas or semicolons; blanks around ':' are
// allowed. Used by vtkParaVizAtomReader; unit tests in Testing/Data/TestAtomText.cxx.
#ifndef paraviz_AtomRadius_h
#define paraviz_AtomRadius_h

#include "Elements.h"

#include <map>
#include <set>
#include <string>

namespace paraviz
{
namespace radius
{

/// The radius of an atom whose element is not known (world units; md.py DEFAULT_RADIUS).
constexpr double DefaultRadius = 1.0;

/// What is known about one atom.
struct Atom
{
  bool HasType = false;
  long long Type = 0;
  /// Atomic number from the file; 0 when unknown.
  int AtomicNumber = 0;
  bool HasFileRadius = false;
  double FileRadius = 0;
};

/**
 * The rules for one read. Set them with Parse (false with `error` naming the property and the
 * token, the rules unchanged otherwise), then ask Radius for each atom.
 */
class Rules
{
public:
  /**
   * Parses the property strings and the scale. `error`, on failure:
   * "TypeElements: cannot read '1:Xx': 'Xx' is not an element symbol (expected pairs such as
   * '1:Al 2:O')", "RadiusScale: ... must be a positive number", ...
   */
  bool Parse(const std::string& typeElements, const std::string& typeRadii, double scale,
             std::string& error);

  /// The radius of `atom` (scaled). `known` (when given) is false when rule 4 applied: no type
  /// radius, no file radius and no element known.
  double Radius(const Atom& atom, bool* known = nullptr) const;

  /// True when the user gave a map keyed by type (TypeElements, or TypeRadii by type): then a
  /// type that falls to DefaultRadius deserves a warning.
  bool HasTypeMap() const { return !this->TypeElement.empty() || !this->TypeRadius.empty(); }

  const std::map<long long, int>& GetTypeElements() const { return this->TypeElement; }
  const std::map<long long, double>& GetTypeRadii() const { return this->TypeRadius; }
  const std::map<int, double>& GetElementRadii() const { return this->ElementRadius; }
  double GetScale() const { return this->Scale; }

private:
  std::map<long long, int> TypeElement;
  std::map<long long, double> TypeRadius;
  std::map<int, double> ElementRadius;
  double Scale = 1.0;
};

/**
 * The warning for the types that fell to DefaultRadius although the user gave a type map
 * (empty when `types` is empty): "type(s) 3 5 have no element in TypeElements and no radius in
 * TypeRadii: radius 1 (DefaultRadius x RadiusScale)".
 */
std::string MissingTypesWarning(const std::set<long long>& types, double scale);

} // namespace radius
} // namespace paraviz

#endif
