// ParaViz core (internal): the messages the exchanges send, shared by the tree and the swap.
#ifndef paraviz_CompositeMessage_h
#define paraviz_CompositeMessage_h

#include "CoverageMask.h"
#include "FrameStats.h"
#include "SubImage.h"

#include <mpi.h>

#include <array>
#include <sstream>
#include <vector>

namespace paraviz
{
namespace message
{

// Tags of the compositor's point-to-point messages.
const int ReduceTag = 0x5056;
const int FinalTag = 0x5057;
const int MaskTag = 0x5058;

/**
 * Every message is one MPI message: this header, then the payload. Pixel messages carry the color
 * span, then (ZBuffer only) the depth span (Encoding Span), or runs "skip, count, colors[,
 * depths]" (Encoding Runs). Mask messages carry EncodeCoverage's runs over [Begin, End) as varints.
 * Eight ints keep the pixel payload 8-byte aligned in the receive buffer.
 */
struct Header
{
  int VisibilityRank; ///< of the sender's group (GroupRank)
  int Begin;
  int End;
  int Width;
  int Height;
  int HasDepth; ///< bit 0: depths follow the colours; bit 1: the sender's SubImage::Blend
  int HullEnd;  ///< last index along the step's axis that the sender's group covers
  int Encoding; ///< SpanEncoding of the payload
};
static_assert(sizeof(Header) == 32, "header must stay 32 bytes");

/// What a pixel message holds besides the pixels.
struct PixelMessage
{
  int VisibilityRank = 0;
  int HullEnd = 0;
  bool WithDepth = false;
  int Encoding = 1; ///< SpanEncoding as an int: 0 Span, 1 Runs
};

/**
 * Sends the pixels of image in [begin, end) (clipped to the image's span), less the `covered`
 * intervals when given, to dest as one message.
 *
 * Span encoding without a mask: the span's pixels as they are (then its depths), sent with a
 * struct datatype over absolute addresses, so nothing is copied (blocking sends only).
 * Otherwise the payload is packed into `scratch` as runs: with Runs encoding only non-empty
 * pixels, with Span encoding every pixel of the uncovered intervals. With `request` the send is
 * an MPI_Isend (scratch must stay untouched until it completes). Counts bytes, the message and the
 * pixels sent in stats.
 */
void SendPixels(MPI_Comm comm, int dest, int tag, const SubImage& image, int begin, int end,
                const std::vector<PixelInterval>* covered, const PixelMessage& what,
                std::vector<uint32_t>& scratch, FrameStats& stats, MPI_Request* request = nullptr);

/**
 * Sends exactly the pixels of `runs` (sorted, disjoint intervals of image's non-empty pixels, as
 * CoveredIntervals gives them, less what need not travel) to dest as one message in the runs
 * encoding: the bytes SendPixels would send for the same pixels, without scanning the image for
 * them (only the runs' pixels are read). The header's span is the runs' extent. Blocking; counts
 * as SendPixels does.
 */
void SendPixelRuns(MPI_Comm comm, int dest, int tag, const SubImage& image,
                   const std::vector<PixelInterval>& runs, const PixelMessage& what,
                   std::vector<uint32_t>& scratch, FrameStats& stats);

/// Receives one message into buffer; returns its header (payload follows it) or nullptr when
/// the message is too short to hold one. final: counted in FinalBytesReceived too.
const Header* ReceiveMessage(MPI_Comm comm, int source, int tag, std::vector<uint32_t>& buffer,
                             int& bytes, FrameStats& stats, bool final = false);

/**
 * Receives a pixel message from source and integrates it into image: Table 3 with the two group
 * ranks (localRank vs the sender's) or the depth test (withDepth). Returns false when the message
 * does not fit the image; *hullEnd gets the sender's HullEnd when given.
 */
bool ReceiveAndIntegrate(MPI_Comm comm, int source, int tag, SubImage& image, bool withDepth,
                         int localRank, std::vector<uint32_t>& buffer, FrameStats& stats,
                         int* hullEnd = nullptr, bool final = false);

/**
 * Occlusion-aware sending, receiving side: sends dest the coverage of image over [begin, end)
 * (clipped to its span), run-length encoded, the runs as varints behind the header
 * (PackVarints); with covers == false an empty mask ("nothing is covered, send everything").
 * Counted in BytesSent/MessagesSent and MaskBytesSent/MaskMessagesSent.
 */
void SendCoverage(MPI_Comm comm, int dest, const SubImage& image, int begin, int end, bool covers,
                  std::vector<uint32_t>& scratch, FrameStats& stats);

/**
 * A coverage mask made of intervals (sorted, disjoint) instead of an image's pixels, in
 * SendCoverage's format (ReceiveCoverage reads it) for an image of width x height. With
 * `request` an MPI_Isend (scratch must stay untouched until it completes). Counted as a mask.
 */
void SendIntervals(MPI_Comm comm, int dest, const std::vector<PixelInterval>& covered, int width,
                   int height, std::vector<uint32_t>& scratch, FrameStats& stats,
                   MPI_Request* request);

/// The sending side: receives a coverage mask from source into covered intervals. False when
/// the message is malformed.
bool ReceiveCoverage(MPI_Comm comm, int source, std::vector<uint32_t>& buffer,
                     std::vector<PixelInterval>& covered, FrameStats& stats);

/**
 * The final hand-off of a tree reduction (the Table-2 tree and the bisection tree): the rank of
 * box `holderBox` (rankOfBox) holds the merged image and sends it to `root`, which clears its own
 * image and takes everything received ("behind all": local rank INT_MAX). Nothing happens when
 * the holder is the root; holderBox < 0: nothing is left (the root clears). False, with a note in
 * `problems`, when the image the root receives does not match.
 */
bool HandOffToRoot(MPI_Comm comm, int holderBox, const std::vector<int>& rankOfBox, int root,
                   bool withDepth, int encoding, SubImage& image, std::vector<uint32_t>& buffer,
                   std::vector<uint32_t>& scratch, FrameStats& stats, std::ostringstream& problems);

/// The inverse of CompositeLayout::BoxOfRank (empty: identity) for a communicator of `size`.
std::vector<int> RankOfBox(const std::vector<int>& boxOfRank, int size);

/// Where an exchange starts from: this rank, the communicator's size, the rank of every box
/// and this rank's box (boxOfRank: CompositeLayout::BoxOfRank, empty for the identity).
struct ExchangeRanks
{
  int Me = 0;
  int Size = 0;
  std::vector<int> RankOfBox;
  int MyBox = 0;
};
ExchangeRanks RanksOf(MPI_Comm comm, const std::vector<int>& boxOfRank);

/**
 * The visibility rank of a partially merged group (the paper's Table 3 "min" rule, made exact
 * when idle boxes are left out). A group that takes part in a step on `axis` covers the whole
 * grid on the axes already reduced, the index interval [coords[axis], hullEnd] on `axis`, and
 * its own coordinates on the axes still to come. Its rank is the Manhattan distance from the
 * viewer cell to that block. With every box active this equals the minimum of the members'
 * ranks; with idle boxes it still counts the idle ones the group spans, which keeps every merge
 * of two contiguous groups in front-to-back order (the minimum over active members alone does
 * not: see the "idle-row-of-the-eye" case of the MPI test).
 */
int GroupRank(const std::array<int, 3>& dims, const std::array<int, 3>& viewer,
              const std::array<int, 3>& coords, int axis, int hullEnd);

} // namespace message
} // namespace paraviz

#endif
