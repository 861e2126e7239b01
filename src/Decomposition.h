// ParaViz core: spatial decomposition of a domain into a Px x Py x Pz grid of boxes.
// No VTK in here: this file is shared by the VTK adapters, the benchmarks and the tests.
#ifndef paraviz_Decomposition_h
#define paraviz_Decomposition_h

#include <array>
#include <string>
#include <vector>

namespace paraviz
{

/**
 * Near-cubic factorisation of P into Px x Py x Pz (Px*Py*Pz == P).
 *
 * The prime factors of P are taken from the largest down and each multiplies the axis that is
 * currently the smallest, ties broken width (x), depth (y), height (z) in that order: P = 2^n grows
 * x, y, z cyclically exactly as the paper's weak-scaling runs do (2 -> 2x1x1, 4 -> 2x2x1,
 * 8 -> 2x2x2, 16 -> 4x2x2, ...). A prime P gives P x 1 x 1. P < 1 is an error (returns {0,0,0}).
 */
std::array<int, 3> FactorGrid(int P);

/**
 * A Px x Py x Pz grid of axis-aligned boxes over a domain.
 *
 * Cuts[a] holds Dims[a] + 1 strictly increasing positions along axis a: box i spans
 * [Cuts[a][i], Cuts[a][i+1]]. Box (i,j,k) has the linear index i + Px*(j + Py*k), which is also its
 * MPI rank unless a caller supplies another mapping.
 */
class Decomposition
{
public:
  Decomposition() = default;

  /// Uniform cuts over bounds = {xmin,xmax,ymin,ymax,zmin,zmax}. Returns false (and leaves the
  /// object invalid) on bad input: dims < 1, non-finite or empty bounds.
  bool SetUniform(const std::array<int, 3>& dims, const std::array<double, 6>& bounds);
  /// Arbitrary per-axis cuts (each Dims[a]+1 strictly increasing finite values).
  bool SetCuts(const std::array<std::vector<double>, 3>& cuts);

  bool IsValid() const { return this->Valid; }
  /// Why the last Set* failed (empty when valid).
  const std::string& GetError() const { return this->Error; }

  const std::array<int, 3>& GetDims() const { return this->Dims; }
  int GetNumberOfBoxes() const { return this->Dims[0] * this->Dims[1] * this->Dims[2]; }
  const std::vector<double>& GetCuts(int axis) const { return this->Cuts[axis]; }
  std::array<double, 6> GetBounds() const;
  std::array<double, 6> GetBoxBounds(int box) const;

  int BoxIndex(const std::array<int, 3>& ijk) const
  {
    return ijk[0] + this->Dims[0] * (ijk[1] + this->Dims[1] * ijk[2]);
  }
  std::array<int, 3> BoxCoords(int box) const
  {
    return { box % this->Dims[0], (box / this->Dims[0]) % this->Dims[1],
      box / (this->Dims[0] * this->Dims[1]) };
  }

  /**
   * Index of the slab along `axis` containing coordinate x, extended beyond the domain:
   * -1 below the first cut, Dims[axis] at or above the last cut.
   * Tie rule: a coordinate exactly on an interior cut belongs to the slab above it
   * (the half-open interval [Cuts[i], Cuts[i+1])). Computed by comparisons only (no floor()).
   */
  int SlabOf(int axis, double x) const;

  /// The owning box of a point, clamped into the grid (points outside go to the nearest box).
  /// Returns -1 for a non-finite point.
  int OwnerOf(const double p[3]) const;

  /**
   * The region box `box` owns, {xlo,xhi,ylo,yhi,zlo,zhi}: a point p belongs to it exactly when
   * lo <= p[a] < hi on every axis a. Interior faces are the box's cuts; a face on the domain
   * boundary is -inf (lower) or +inf (upper), so the regions of all boxes tile the whole space
   * and a point's region is that of OwnerOf(p) (same half-open rule as SlabOf: a point on a cut
   * belongs to the box above it). An invalid box gives an empty region (lo = +inf, hi = -inf).
   */
  std::array<double, 6> OwnedRegion(int box) const;

private:
  bool Valid = false;
  std::string Error;
  std::array<int, 3> Dims{ { 0, 0, 0 } };
  std::array<std::vector<double>, 3> Cuts;
};

} // namespace paraviz

#endif
