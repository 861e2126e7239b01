// ParaViz benchmarks: ParaView's bundled IceT (2.2) as a compositor of pre-rendered sub-images,
// configured the way ParaView's vtkIceTCompositePass configures it for a single tile, with a
// communicator that counts every byte and message IceT sends.
#ifndef paraviz_bench_IceTCompositor_h
#define paraviz_bench_IceTCompositor_h

#include "FrameStats.h"
#include "SubImage.h"

#include <mpi.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace paraviz
{
namespace bench
{

/**
 * What IceT's communicator was asked to move during one composite, per rank. Point-to-point
 * calls (Send, Isend, Sendrecv) count their payload and one message each. Collectives
 * (Gather, Gatherv, Allgather, Alltoall) count their logical payload: one message of the
 * contribution to every receiving rank (MPI may route it differently inside the collective).
 * BytesTo[r] is indexed by rank in the communicator given to Initialize, also for the subset
 * communicators IceT creates, so received bytes are exact after a reduce-scatter.
 */
struct IceTCommCounters
{
  std::vector<std::uint64_t> BytesTo;
  std::vector<std::uint64_t> MessagesTo;
  void Reset(int size);
};

class IceTCompositor
{
public:
  enum class Mode
  {
    Depth,  ///< ICET_COMPOSITE_MODE_Z_BUFFER, float depth, as ParaView without ordering
    Ordered ///< ICET_COMPOSITE_MODE_BLEND + ICET_ORDERED_COMPOSITE, color only
  };

  IceTCompositor();
  ~IceTCompositor();
  IceTCompositor(const IceTCompositor&) = delete;
  IceTCompositor& operator=(const IceTCompositor&) = delete;

  /// Collective over comm. Creates the IceT context (on a counting communicator) for a
  /// width x height single tile displayed on rank 0. Returns false with *error on failure.
  bool Initialize(MPI_Comm comm, int width, int height, std::string* error);

  /**
   * Collective: composites `image` (Depth must be present in Depth mode) of every rank.
   * `order` (Ordered mode) lists the ranks front to back, the same on every rank.
   * On rank 0 `result` receives the final image (empty pixels alpha 0, span set).
   * `stats` gets CompositeSeconds (this rank, from entry to IceT's return, including the
   * valid-pixel viewport scan), BytesSent, BytesReceived and MessagesSent; PixelsMerged is left
   * 0 because IceT does not expose it. Returns false with *error on a setup or IceT error.
   */
  bool Composite(Mode mode, const SubImage& image, const std::vector<int>& order, SubImage* result,
                 FrameStats& stats, std::string* error);

  /// IceT's names of the strategies in use (valid after Initialize), e.g. "Sequential"/"Radix-k".
  std::string GetStrategyName() const;
  std::string GetSingleImageStrategyName() const;
  /// IceT's own ICET_BYTES_SENT of the last composite on this rank (a cross-check).
  double GetIceTBytesSent() const { return this->LastIceTBytesSent; }
  /// IceT's ICET_COMPOSITE_TIME of the last composite on this rank.
  double GetIceTCompositeTime() const { return this->LastIceTCompositeTime; }

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
  double LastIceTBytesSent = 0;
  double LastIceTCompositeTime = 0;
};

} // namespace bench
} // namespace paraviz

#endif
