// Prints the readers' element table, one "Z symbol covalent-radius" line per element, then
// "default <radius>": what Testing/Data/check_element_radii.py compares with
// Plugin/paraviz/md.py (ELEMENT_RADII, ELEMENTS, DEFAULT_RADIUS), so the two tables stay one.
#include "AtomRadius.h"
#include "AtomText.h"
#include "Elements.h"

#include <cstdio>

int main()
{
  for (const paraviz::text::Element& e : paraviz::text::Elements())
  {
    std::printf("%d %s %.4f\n", e.AtomicNumber, e.Symbol, e.CovalentRadius);
  }
  std::printf("default %.4f\n", paraviz::radius::DefaultRadius);
  return 0;
}
