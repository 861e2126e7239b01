// ParaViz core: spatial decomposition of a domain into boxes: a Px x Py x Pz grid, or the leaves
// of a recursive bisection (a k-d tree of axis-aligned splits).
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
 * One node of a bisection tree. A split (Axis 0, 1 or 2) divides its region at Split: the part
 * below (x[Axis] < Split) is node Low, the part at or above it node High (the half-open rule of
 * Decomposition::SlabOf). A leaf (Axis -1) is box Box.
 */
struct BisectionNode
{
  int Axis = -1;
  double Split = 0.0;
  int Low = -1;
  int High = -1;
  int Box = -1;
};

/**
 * Boxes over a domain: a Px x Py x Pz grid, or the leaves of a bisection tree.
 *
 * Grid: Cuts[a] holds Dims[a] + 1 strictly increasing positions along axis a: box i spans
 * [Cuts[a][i], Cuts[a][i+1]]. Box (i,j,k) has the linear index i + Px*(j + Py*k), which is also its
 * MPI rank unless a caller supplies another mapping.
 *
 * Parallelepiped grid (SetCell after SetUniform/SetCuts): the same grid in the fractional
 * coordinates f of a cell, x = Origin + f0 A + f1 B + f2 C (a triclinic simulation box and the
 * grid LAMMPS builds in its lamda coordinates). Cuts, SlabOf and OwnedRegion are then fractional
 * ("grid coordinates": ToGrid maps a point there); GetBounds and GetBoxBounds stay Cartesian
 * (the axis-aligned bounds of the parallelepipeds). An affine map keeps planes planes, so every
 * rule of the axis-aligned grid (visibility order, reduction, clip, ghosts) holds in grid
 * coordinates.
 *
 * Bisection: node 0 is the root; every split cuts its region in two at a plane strictly inside
 * it; box b is the leaf with Box == b (every box 0..N-1 exactly once). A grid is a bisection too,
 * but keeps its own form: its visibility order (Table 1), reduction (Table 2) and swap use the
 * grid's coordinates. The grid accessors (GetDims, GetCuts, SlabOf, BoxIndex, BoxCoords) are for
 * grids only (IsGrid()); everything else works for both.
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
  /**
   * A bisection tree over the finite domain `bounds`. Returns false (object invalid, GetError
   * says why) unless node 0 is the root of a tree using every node once, every split is finite
   * and strictly inside its node's part of the domain, and the leaves hold the boxes 0..N-1
   * exactly once.
   */
  bool SetBisection(const std::array<double, 6>& bounds, const std::vector<BisectionNode>& nodes);
  /**
   * Makes the current grid a parallelepiped grid: its cuts become fractional coordinates of
   * the cell with corner `origin` and edge vectors edges[0..2] (A, B, C). False (object
   * invalid) for a bisection or a degenerate cell (edges not finite or nearly coplanar).
   */
  bool SetCell(const std::array<double, 3>& origin,
               const std::array<std::array<double, 3>, 3>& edges);
  /// A parallelepiped grid (SetCell).
  bool HasCell() const { return this->CellSet; }
  const std::array<double, 3>& GetCellOrigin() const { return this->CellOrigin; }
  const std::array<std::array<double, 3>, 3>& GetCellEdges() const { return this->CellEdges; }
  /// A model point in grid coordinates (fractional for a cell; itself otherwise).
  std::array<double, 3> ToGrid(const double p[3]) const;
  /// A direction in grid coordinates (the cell's inverse linear map; itself otherwise).
  std::array<double, 3> DirectionToGrid(const std::array<double, 3>& d) const;
  /// How far a Cartesian distance reaches along grid axis a: |row a of the inverse cell| (1
  /// without a cell); a sphere of radius r reaches grid planes within r * GridReach(a).
  double GridReach(int axis) const { return this->CellSet ? this->InverseRowNorm[axis] : 1.0; }

  bool IsValid() const { return this->Valid; }
  /// Why the last Set* failed (empty when valid).
  const std::string& GetError() const { return this->Error; }
  /// A grid (SetUniform, SetCuts) rather than a bisection tree (SetBisection).
  bool IsGrid() const { return this->Nodes.empty(); }
  /// The tree of a bisection (empty for a grid).
  const std::vector<BisectionNode>& GetBisection() const { return this->Nodes; }
  /// "2x2x1" for a grid ("2x2x1 cell" for a parallelepiped one), "bisection of 7" for a tree:
  /// the layout in the `partition` statistic.
  std::string Describe() const;

  /// Grid only: {Px, Py, Pz} ({0, 0, 0} for a bisection).
  const std::array<int, 3>& GetDims() const { return this->Dims; }
  int GetNumberOfBoxes() const;
  /// Grid only.
  const std::vector<double>& GetCuts(int axis) const { return this->Cuts[axis]; }
  std::array<double, 6> GetBounds() const;
  /// The box's part of the domain (its owned region clipped to GetBounds()).
  std::array<double, 6> GetBoxBounds(int box) const;
  /// The Cartesian bounds of every point within Cartesian distance `reach` of each face plane
  /// of the box (what BoxesWithinReach lets in as ghosts): GetBoxBounds grown by reach, or for a
  /// parallelepiped the bounds of its fractional box grown by reach * GridReach per axis.
  std::array<double, 6> GetReachBounds(int box, double reach) const;

  /**
   * Every box whose owned region (OwnedRegion) grown by reach >= 0 contains p (closed), in
   * increasing box order, appended to `boxes`: the boxes a sphere of radius <= reach centred at p
   * can reach into (the ghost rule, one for the whole code). The test is separable per axis, so it
   * is exact for any reach, also one wider than a box. Nothing for a non-finite p.
   */
  void BoxesWithinReach(const double p[3], double reach, std::vector<int>& boxes) const;

  /// The whole decomposition as doubles (kind, then dims and cuts or bounds and nodes) for one
  /// MPI message or one field-data array; Unpack() is its inverse (false: not a valid one).
  std::vector<double> Pack() const;
  bool Unpack(const std::vector<double>& packed);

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

  /// The owning box of a point, clamped into the grid (points outside go to the nearest box;
  /// for a bisection the tree's regions cover all space). Returns -1 for a non-finite point.
  int OwnerOf(const double p[3]) const;
  /**
   * OwnerOf(p), and in `alone` whether the owner is the only box within `reach` of p, that is
   * BoxesWithinReach(p, reach) would list the owner and nothing else (decided from the owner's
   * own slabs, or the tree path to it, with BoxesWithinReach's comparisons). One pass for what
   * most points of a partition need: only those near a face go on to BoxesWithinReach.
   */
  int OwnerOf(const double p[3], double reach, bool& alone) const;

  /**
   * The region box `box` owns, {xlo,xhi,ylo,yhi,zlo,zhi}: a point p belongs to it exactly when
   * lo <= p[a] < hi on every axis a. Interior faces are the box's cuts; a face on the domain
   * boundary is -inf (lower) or +inf (upper), so the regions of all boxes tile the whole space
   * and a point's region is that of OwnerOf(p) (same half-open rule as SlabOf: a point on a cut
   * belongs to the box above it). An invalid box gives an empty region (lo = +inf, hi = -inf).
   */
  std::array<double, 6> OwnedRegion(int box) const;

private:
  bool Invalid(const std::string& why);

  bool Valid = false;
  std::string Error;
  std::array<int, 3> Dims{ { 0, 0, 0 } };
  std::array<std::vector<double>, 3> Cuts;
  // Bisection: the tree, its domain and every box's owned region (infinite outer faces).
  std::vector<BisectionNode> Nodes;
  std::array<double, 6> TreeBounds{ { 0, 0, 0, 0, 0, 0 } };
  std::vector<std::array<double, 6>> Regions;
  // Parallelepiped grid: the cell and its inverse (grid coordinates = Inverse (x - Origin)).
  bool CellSet = false;
  std::array<double, 3> CellOrigin{ { 0, 0, 0 } };
  std::array<std::array<double, 3>, 3> CellEdges{};
  std::array<std::array<double, 3>, 3> Inverse{};
  std::array<double, 3> InverseRowNorm{ { 1, 1, 1 } };
};

/**
 * Recognises a bisection in a set of boxes ({xlo,xhi,...} each, e.g. the ranks' sub-domains or
 * point bounds): splits the set recursively by axis-aligned planes that cross no box (a box
 * lies entirely on one side: hi <= plane <= lo of the boxes above, or hi < lo with `strict`,
 * for point bounds whose faces are not shared), the most even split first (ties: lower axis).
 * A split between touching boxes lies on their common face, between separated ones half-way.
 * Input box i becomes box i of the tree. Returns false with a reason naming a set of boxes that
 * no plane separates (overlapping or interlocking boxes, e.g. a pinwheel), or a non-finite box.
 * `bounds` is the domain for SetBisection (the boxes' union).
 */
bool RecogniseBisection(const std::vector<std::array<double, 6>>& boxes, bool strict,
                        std::vector<BisectionNode>& nodes, std::array<double, 6>& bounds,
                        std::string& why);

} // namespace paraviz

#endif
