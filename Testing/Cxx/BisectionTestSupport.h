// Random bisection trees for the core's tests (TestBisection, TestCompositorMPI): uneven splits
// on random axes, leaves numbered in low-first order (the leftmost leaf is box 0).
#ifndef paraviz_BisectionTestSupport_h
#define paraviz_BisectionTestSupport_h

#include "Decomposition.h"

#include <array>
#include <random>
#include <vector>

namespace coretest
{

/**
 * A bisection of `leaves` boxes over `bounds`: each split gives a random share (at least one) of
 * its leaves to each side, on a random axis, at a random place between 15% and 85% of the
 * region (so splits are uneven in both count and size). Depth up to `leaves - 1`.
 */
inline paraviz::Decomposition RandomBisection(int leaves, const std::array<double, 6>& bounds,
                                              std::mt19937& rng)
{
  std::vector<paraviz::BisectionNode> nodes(1);
  int nextBox = 0;
  std::uniform_real_distribution<double> place(0.15, 0.85);
  struct Item
  {
    int Node;
    int Leaves;
    std::array<double, 6> Region;
  };
  // Depth first, low side first, so that boxes are numbered left to right.
  std::vector<Item> stack{ { 0, leaves, bounds } };
  while (!stack.empty())
  {
    const Item it = stack.back();
    stack.pop_back();
    if (it.Leaves == 1)
    {
      nodes[it.Node].Box = nextBox++;
      continue;
    }
    const int axis = static_cast<int>(rng() % 3);
    const int low = 1 + static_cast<int>(rng() % static_cast<unsigned>(it.Leaves - 1));
    const double lo = it.Region[2 * axis], hi = it.Region[2 * axis + 1];
    const double split = lo + place(rng) * (hi - lo);
    const int first = static_cast<int>(nodes.size());
    nodes.resize(nodes.size() + 2);
    nodes[it.Node].Axis = axis;
    nodes[it.Node].Split = split;
    nodes[it.Node].Low = first;
    nodes[it.Node].High = first + 1;
    Item below{ first, low, it.Region }, above{ first + 1, it.Leaves - low, it.Region };
    below.Region[2 * axis + 1] = split;
    above.Region[2 * axis] = split;
    stack.push_back(above);
    stack.push_back(below);
  }
  paraviz::Decomposition d;
  d.SetBisection(bounds, nodes);
  return d;
}

} // namespace coretest

#endif
