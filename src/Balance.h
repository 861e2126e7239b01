// ParaViz core: balanced decompositions, cut where the atoms are (the partition filter's
// Balance property). Pure functions of a sample of the points, plus the collective that gathers
// the same sample on every rank. MPI only, no VTK.
#ifndef paraviz_Balance_h
#define paraviz_Balance_h

#include "Decomposition.h"

#include <mpi.h>

#include <array>
#include <string>
#include <vector>

namespace paraviz
{
namespace balance
{

/// How the partition filter cuts the domain (the values of its Balance property).
enum class Balance
{
  Uniform = 0,   ///< equal boxes of a Px x Py x Pz grid (the paper's)
  Slabs = 1,     ///< a Px x Py x Pz grid, per axis cuts with equal atoms per slab
  Bisection = 2, ///< a k-d tree with equal atoms per leaf, any rank count
  Keep = 3       ///< no cut: the data stays where it is, its layout recognised from the ranks'
                 ///< bounds (layout::FromBounds: a grid or a bisection, e.g. RedistributeDataSet's)
};

/// "Uniform", "Slabs", "Bisection", "Keep" (the property's enumeration text).
const char* BalanceName(Balance b);

/**
 * Slabs: a dims grid over `bounds` whose cuts along each cut axis a lie at the quantiles
 * i / dims[a] of the sample's coordinates a (half-way between the two samples that straddle the
 * quantile), like LAMMPS `balance shift`: equal atoms per slab along every axis (not per box: a
 * grid cannot do that in general). An axis whose quantiles do not give strictly increasing cuts
 * inside the bounds (too few distinct coordinates) is cut uniformly. `sample` holds x y z
 * interleaved. False (d invalid) for bad dims or bounds.
 */
bool BalancedSlabs(const std::vector<double>& sample, const std::array<int, 3>& dims,
                   const std::array<double, 6>& bounds, Decomposition& d);

/**
 * Bisection: a k-d tree of `leaves` leaves over `bounds` with equal sample points per leaf:
 * each node with n leaves gives floor(n/2) of them to its lower side and splits the longest
 * extent of its points (ties: lower axis) at the matching quantile, half-way between the two
 * points that straddle it (a point on the split goes above it: the half-open rule). A node
 * without points, or whose quantile falls outside its part of the domain, splits its part in
 * the same proportion. Boxes are numbered left to right (low side first). Deterministic: the
 * same sample gives the same tree on every rank. False (d invalid) for leaves < 1 or bad bounds.
 */
bool BalancedBisection(const std::vector<double>& sample, int leaves,
                       const std::array<double, 6>& bounds, Decomposition& d);

/// Every stride-th point makes a sample of at most `cap` points out of `globalCount`: the
/// stride, >= 1.
long long SampleStride(long long globalCount, long long cap);

/// The largest sample Balance gathers (points; 24 bytes each on every rank).
constexpr long long MaxSample = 1 << 18;

/**
 * Collective: every rank's `local` sample (x y z interleaved) concatenated in rank order, on
 * every rank (one MPI_Allgather of the counts, one MPI_Allgatherv of the values).
 */
std::vector<double> GatherSample(MPI_Comm comm, const std::vector<double>& local);

} // namespace balance
} // namespace paraviz

#endif
