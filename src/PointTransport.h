// ParaViz: the all-to-all move of point copies to the ranks that need them (MPI only, no VTK).
//
// The partition filter, the readers and the in situ adaptor (VTKModule/IO/vtkParaVizPointExchange)
// plan where every copy of a point goes (a SendList: destination rank, source point, ghost or
// owner copy); a PointTransport orders the copies by destination once and then moves any number
// of per-point arrays of fixed-size tuples, each in rounds of a bounded size so that no rank
// allocates a send buffer of a whole array. Unit test: Testing/Cxx/TestPointTransportMPI.cxx.
#ifndef paraviz_PointTransport_h
#define paraviz_PointTransport_h

#include "HugePages.h"

#include <mpi.h>

#include <cstddef>
#include <vector>

namespace paraviz
{
/**
 * What to send: one entry per copy of an input point, Dest[k] the rank it goes to, Source[k] the
 * input point, Ghost[k] 1 for a ghost copy (a box that does not own the point), 0 for the owner's
 * copy. A point can have one owner entry and any number of ghost entries.
 */
struct SendList
{
  std::vector<int> Dest;
  std::vector<long long> Source;
  std::vector<unsigned char> Ghost;

  void Add(int dest, long long source, bool ghost)
  {
    this->Dest.push_back(dest);
    this->Source.push_back(source);
    this->Ghost.push_back(ghost ? 1 : 0);
  }

  /// Room for `n` copies (huge pages advised): the planners' push_backs then neither move the
  /// lists nor fault once per 4 KiB.
  void Reserve(size_t n)
  {
    ReserveHugePages(this->Dest, n);
    ReserveHugePages(this->Source, n);
    ReserveHugePages(this->Ghost, n);
  }

  void Swap(SendList& other)
  {
    this->Dest.swap(other.Dest);
    this->Source.swap(other.Source);
    this->Ghost.swap(other.Ghost);
  }
};

/**
 * The move of the copies of a SendList to their ranks. `localOnly` (one rank, or data already in
 * place with nothing to exchange) compacts locally without communicating; then every entry must
 * go to rank 0 of a one-rank transport or to this rank.
 *
 * Memory: the order of the entries (9 bytes each) is all it keeps. An array travels in rounds of
 * at most about `roundBytes` per rank (the same number of rounds on every rank, each round one
 * MPI_Alltoallv of a slice of every destination's tuples), packed into one round's send buffer
 * and received in place into the output: no full-size send buffer. Locally the tuples are copied
 * straight from the input to the output. The copies a rank receives are in the order of their
 * source ranks, each source's in its SendList order.
 */
class PointTransport
{
public:
  static constexpr long long DefaultRoundBytes = 4 << 20;

  /// Consumes `sends` (freed before the constructor returns). Collective unless `localOnly`.
  PointTransport(SendList&& sends, int P, MPI_Comm comm, bool localOnly,
                 long long roundBytes = DefaultRoundBytes);

  /// The copies this rank receives.
  long long GetOutCount() const { return this->OutCount; }

  /// Copies sent to and received from other ranks than `rank`.
  void Count(int rank, long long& sent, long long& received) const;

  /// Collective. Whether every rank's send and receive buffers of `rowBytes` per tuple fit MPI's
  /// int byte counts.
  bool Fits(size_t rowBytes) const;

  /// Collective unless local. Moves the tuples of `in` (`tupleBytes` each, indexed by SendList
  /// source; null: nothing to send) into `out`, which holds GetOutCount() tuples.
  void Move(const void* in, void* out, int tupleBytes) const;

  /// Collective unless local. One byte per received copy into `out`: `ghostValue` for a ghost
  /// copy, 0 for an owner copy.
  void MoveGhostFlags(unsigned char* out, unsigned char ghostValue) const;

private:
  /// Collective unless local. `pack(k, to)` writes the tuple of entry k (in destination order)
  /// at `to`; the tuples this rank receives land in `out`.
  template <typename Pack>
  void Send(Pack pack, char* out, int tupleBytes) const;

  int P;
  MPI_Comm Comm;
  bool LocalOnly;
  long long RoundBytes;
  std::vector<int> SendCounts;
  std::vector<int> RecvCounts;
  std::vector<long long> Start;
  std::vector<long long> RecvStart;
  std::vector<long long> Order;
  std::vector<unsigned char> Ghost;
  long long OutCount = 0;
  long long MostTuples = 0;
};
} // namespace paraviz

#endif
