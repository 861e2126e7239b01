// ParaViz benchmarks: IceT as ParaView 5.11 uses it, on pre-rendered sub-images.
#include "IceTCompositor.h"

#include <IceT.h>
#include <IceTMPI.h>

#include <algorithm>
#include <cstring>

namespace paraviz
{
namespace bench
{

void IceTCommCounters::Reset(int size)
{
  this->BytesTo.assign(static_cast<std::size_t>(size), 0);
  this->MessagesTo.assign(static_cast<std::size_t>(size), 0);
}

namespace
{

// ---------------------------------------------------------------------------------------------
// A counting IceTCommunicator: a table of function pointers that forwards every call to the
// communicator made by icetCreateMPICommunicator and records what is sent, and to whom.
struct CountingData
{
  IceTCommunicator Inner = ICET_COMM_NULL;
  IceTCommCounters* Counters = nullptr;
  std::vector<int> ToBase; // rank in this communicator -> rank in the base communicator
};

CountingData* Data(IceTCommunicator self)
{
  return static_cast<CountingData*>(self->data);
}

std::uint64_t TypeSize(IceTEnum type)
{
  switch (type)
  {
    case ICET_BOOLEAN:
    case ICET_BYTE:
      return 1;
    case ICET_SHORT:
      return 2;
    case ICET_INT:
    case ICET_FLOAT:
      return 4;
    case ICET_DOUBLE:
      return 8;
    case ICET_POINTER:
      return sizeof(void*);
    default:
      return 1;
  }
}

void CountTo(IceTCommunicator self, int dest, int count, IceTEnum type)
{
  CountingData* d = Data(self);
  if (dest < 0 || dest >= static_cast<int>(d->ToBase.size()) || count <= 0)
  {
    return;
  }
  const int base = d->ToBase[static_cast<std::size_t>(dest)];
  d->Counters->BytesTo[static_cast<std::size_t>(base)] +=
    static_cast<std::uint64_t>(count) * TypeSize(type);
  d->Counters->MessagesTo[static_cast<std::size_t>(base)] += 1;
}

void CountToAllOthers(IceTCommunicator self, int count, IceTEnum type)
{
  CountingData* d = Data(self);
  const int me = d->Inner->Comm_rank(d->Inner);
  const int n = d->Inner->Comm_size(d->Inner);
  for (int r = 0; r < n; ++r)
  {
    if (r != me)
    {
      CountTo(self, r, count, type);
    }
  }
}

IceTCommunicator Wrap(IceTCommunicator inner, IceTCommCounters* counters, std::vector<int> toBase);

IceTCommunicator CDuplicate(IceTCommunicator self)
{
  CountingData* d = Data(self);
  IceTCommunicator dup = d->Inner->Duplicate(d->Inner);
  if (dup == ICET_COMM_NULL)
  {
    return ICET_COMM_NULL;
  }
  return Wrap(dup, d->Counters, d->ToBase);
}

void CDestroy(IceTCommunicator self)
{
  CountingData* d = Data(self);
  if (d->Inner != ICET_COMM_NULL)
  {
    d->Inner->Destroy(d->Inner);
  }
  delete d;
  delete self;
}

IceTCommunicator CSubset(IceTCommunicator self, int count, const IceTInt32* ranks)
{
  CountingData* d = Data(self);
  IceTCommunicator sub = d->Inner->Subset(d->Inner, count, ranks);
  if (sub == ICET_COMM_NULL)
  {
    return ICET_COMM_NULL;
  }
  std::vector<int> toBase(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
  {
    toBase[static_cast<std::size_t>(i)] = d->ToBase[static_cast<std::size_t>(ranks[i])];
  }
  return Wrap(sub, d->Counters, std::move(toBase));
}

void CBarrier(IceTCommunicator self)
{
  Data(self)->Inner->Barrier(Data(self)->Inner);
}

void CSend(IceTCommunicator self, const void* buf, int count, IceTEnum type, int dest, int tag)
{
  CountTo(self, dest, count, type);
  Data(self)->Inner->Send(Data(self)->Inner, buf, count, type, dest, tag);
}

void CRecv(IceTCommunicator self, void* buf, int count, IceTEnum type, int src, int tag)
{
  Data(self)->Inner->Recv(Data(self)->Inner, buf, count, type, src, tag);
}

void CSendrecv(IceTCommunicator self, const void* sendbuf, int sendcount, IceTEnum sendtype,
               int dest, int sendtag, void* recvbuf, int recvcount, IceTEnum recvtype, int src,
               int recvtag)
{
  CountTo(self, dest, sendcount, sendtype);
  Data(self)->Inner->Sendrecv(Data(self)->Inner, sendbuf, sendcount, sendtype, dest, sendtag,
                              recvbuf, recvcount, recvtype, src, recvtag);
}

void CGather(IceTCommunicator self, const void* sendbuf, int sendcount, IceTEnum type,
             void* recvbuf, int root)
{
  CountingData* d = Data(self);
  if (d->Inner->Comm_rank(d->Inner) != root)
  {
    CountTo(self, root, sendcount, type);
  }
  d->Inner->Gather(d->Inner, sendbuf, sendcount, type, recvbuf, root);
}

void CGatherv(IceTCommunicator self, const void* sendbuf, int sendcount, IceTEnum type,
              void* recvbuf, const int* recvcounts, const int* recvoffsets, int root)
{
  CountingData* d = Data(self);
  if (d->Inner->Comm_rank(d->Inner) != root)
  {
    CountTo(self, root, sendcount, type);
  }
  d->Inner->Gatherv(d->Inner, sendbuf, sendcount, type, recvbuf, recvcounts, recvoffsets, root);
}

void CAllgather(IceTCommunicator self, const void* sendbuf, int sendcount, IceTEnum type,
                void* recvbuf)
{
  CountToAllOthers(self, sendcount, type);
  Data(self)->Inner->Allgather(Data(self)->Inner, sendbuf, sendcount, type, recvbuf);
}

void CAlltoall(IceTCommunicator self, const void* sendbuf, int sendcount, IceTEnum type,
               void* recvbuf)
{
  CountToAllOthers(self, sendcount, type);
  Data(self)->Inner->Alltoall(Data(self)->Inner, sendbuf, sendcount, type, recvbuf);
}

IceTCommRequest CIsend(IceTCommunicator self, const void* buf, int count, IceTEnum type, int dest,
                       int tag)
{
  CountTo(self, dest, count, type);
  return Data(self)->Inner->Isend(Data(self)->Inner, buf, count, type, dest, tag);
}

IceTCommRequest CIrecv(IceTCommunicator self, void* buf, int count, IceTEnum type, int src, int tag)
{
  return Data(self)->Inner->Irecv(Data(self)->Inner, buf, count, type, src, tag);
}

void CWait(IceTCommunicator self, IceTCommRequest* request)
{
  Data(self)->Inner->Wait(Data(self)->Inner, request);
}

int CWaitany(IceTCommunicator self, int count, IceTCommRequest* requests)
{
  return Data(self)->Inner->Waitany(Data(self)->Inner, count, requests);
}

int CCommSize(IceTCommunicator self)
{
  return Data(self)->Inner->Comm_size(Data(self)->Inner);
}

int CCommRank(IceTCommunicator self)
{
  return Data(self)->Inner->Comm_rank(Data(self)->Inner);
}

IceTCommunicator Wrap(IceTCommunicator inner, IceTCommCounters* counters, std::vector<int> toBase)
{
  auto* d = new CountingData;
  d->Inner = inner;
  d->Counters = counters;
  d->ToBase = std::move(toBase);
  auto* c = new IceTCommunicatorStruct;
  std::memset(c, 0, sizeof(*c));
  c->Duplicate = CDuplicate;
  c->Destroy = CDestroy;
  c->Subset = CSubset;
  c->Barrier = CBarrier;
  c->Send = CSend;
  c->Recv = CRecv;
  c->Sendrecv = CSendrecv;
  c->Gather = CGather;
  c->Gatherv = CGatherv;
  c->Allgather = CAllgather;
  c->Alltoall = CAlltoall;
  c->Isend = CIsend;
  c->Irecv = CIrecv;
  c->Wait = CWait;
  c->Waitany = CWaitany;
  c->Comm_size = CCommSize;
  c->Comm_rank = CCommRank;
  c->data = d;
  return c;
}

const char* IceTErrorName(IceTEnum e)
{
  switch (e)
  {
    case ICET_NO_ERROR:
      return "no error";
    case ICET_SANITY_CHECK_FAIL:
      return "ICET_SANITY_CHECK_FAIL";
    case ICET_INVALID_ENUM:
      return "ICET_INVALID_ENUM";
    case ICET_BAD_CAST:
      return "ICET_BAD_CAST";
    case ICET_OUT_OF_MEMORY:
      return "ICET_OUT_OF_MEMORY";
    case ICET_INVALID_OPERATION:
      return "ICET_INVALID_OPERATION";
    case ICET_INVALID_VALUE:
      return "ICET_INVALID_VALUE";
    default:
      return "unknown IceT error";
  }
}

/// The bounding rectangle {x, y, width, height} of image's non-empty pixels; left as it is
/// (all zero) for an empty image.
void ValidPixelViewport(const SubImage& image, IceTInt viewport[4])
{
  if (!image.IsEmpty())
  {
    const int w = image.Width;
    const int y0 = image.Begin / w;
    const int y1 = (image.End - 1) / w;
    int x0 = w;
    int x1 = -1;
    const uint32_t* c = image.Color.data();
    for (int y = y0; y <= y1; ++y)
    {
      const uint32_t* row = c + static_cast<std::size_t>(y) * w;
      int a = 0;
      while (a < x0 && IsEmptyPixel(row[a]))
      {
        ++a;
      }
      if (a < x0)
      {
        x0 = a;
      }
      int b = w - 1;
      while (b > x1 && IsEmptyPixel(row[b]))
      {
        --b;
      }
      if (b > x1)
      {
        x1 = b;
      }
    }
    if (x1 >= x0)
    {
      viewport[0] = x0;
      viewport[1] = y0;
      viewport[2] = x1 - x0 + 1;
      viewport[3] = y1 - y0 + 1;
    }
  }
}

} // namespace

struct IceTCompositor::Internals
{
  MPI_Comm Comm = MPI_COMM_NULL;
  int Rank = 0;
  int Size = 0;
  int Width = 0;
  int Height = 0;
  IceTCommCounters Counters;
  IceTContext Context = nullptr;
  std::vector<IceTInt> Order;
};

IceTCompositor::IceTCompositor()
  : Impl(new Internals)
{
}

IceTCompositor::~IceTCompositor()
{
  if (this->Impl->Context)
  {
    icetDestroyContext(this->Impl->Context);
  }
}

bool IceTCompositor::Initialize(MPI_Comm comm, int width, int height, std::string* error)
{
  if (this->Impl->Context)
  {
    if (error)
    {
      *error = "IceTCompositor::Initialize called twice";
    }
    return false;
  }
  if (width < 1 || height < 1)
  {
    if (error)
    {
      *error = "IceTCompositor: image size must be positive";
    }
    return false;
  }
  Internals& in = *this->Impl;
  in.Comm = comm;
  MPI_Comm_rank(comm, &in.Rank);
  MPI_Comm_size(comm, &in.Size);
  in.Width = width;
  in.Height = height;
  in.Counters.Reset(in.Size);

  std::vector<int> identity(static_cast<std::size_t>(in.Size));
  for (int r = 0; r < in.Size; ++r)
  {
    identity[static_cast<std::size_t>(r)] = r;
  }
  // As vtkIceTContext::SetController: IceT duplicates the communicator it is given, so the
  // wrapper made here can be destroyed right away (its duplicate keeps counting).
  IceTCommunicator wrapped = Wrap(icetCreateMPICommunicator(comm), &in.Counters, identity);
  in.Context = icetCreateContext(wrapped);
  wrapped->Destroy(wrapped);
  if (!in.Context)
  {
    if (error)
    {
      *error = "icetCreateContext failed";
    }
    return false;
  }
  icetSetContext(in.Context);
  icetDiagnostics(ICET_DIAG_ERRORS);

  // vtkIceTCompositePass::UpdateTileInformation / SetupContext for one tile (no tile display):
  // a single tile covering the whole image, shown on rank 0; the sequential strategy (IceT then
  // runs its single-image strategy, left at IceT's default as ParaView leaves it).
  icetResetTiles();
  icetAddTile(0, 0, width, height, 0);
  icetPhysicalRenderSize(width, height);
  icetStrategy(ICET_STRATEGY_SEQUENTIAL);
  icetEnable(ICET_FLOATING_VIEWPORT);
  icetDisable(ICET_RENDER_EMPTY_IMAGES);
  // Each rank has its own data (ParaView: icetDataReplicationGroupColor(local process id)).
  icetDataReplicationGroupColor(static_cast<IceTInt>(in.Rank));

  const IceTEnum e = icetGetError();
  if (e != ICET_NO_ERROR)
  {
    if (error)
    {
      *error = std::string("IceT setup failed: ") + IceTErrorName(e);
    }
    return false;
  }
  return true;
}

std::string IceTCompositor::GetStrategyName() const
{
  if (!this->Impl->Context)
  {
    return std::string();
  }
  icetSetContext(this->Impl->Context);
  const char* n = icetGetStrategyName();
  return n ? n : "";
}

std::string IceTCompositor::GetSingleImageStrategyName() const
{
  if (!this->Impl->Context)
  {
    return std::string();
  }
  icetSetContext(this->Impl->Context);
  const char* n = icetGetSingleImageStrategyName();
  return n ? n : "";
}

bool IceTCompositor::Composite(Mode mode, const SubImage& image, const std::vector<int>& order,
                               SubImage* result, FrameStats& stats, std::string* error)
{
  Internals& in = *this->Impl;
  std::string msg;
  if (!in.Context)
  {
    msg = "IceTCompositor::Composite before Initialize";
  }
  else if (image.Width != in.Width || image.Height != in.Height ||
           static_cast<int>(image.Color.size()) != in.Width * in.Height)
  {
    msg = "IceTCompositor: sub-image size does not match the IceT context";
  }
  else if (mode == Mode::Depth && !image.HasDepth())
  {
    msg = "IceTCompositor: depth mode needs a depth buffer";
  }
  else if (mode == Mode::Ordered && static_cast<int>(order.size()) != in.Size)
  {
    msg = "IceTCompositor: ordered mode needs one entry per rank in the composite order";
  }
  if (!msg.empty())
  {
    if (error)
    {
      *error = msg;
    }
    return false;
  }

  icetSetContext(in.Context);
  // vtkIceTCompositePass::SetupContext, per frame.
  if (mode == Mode::Depth)
  {
    icetSetColorFormat(ICET_IMAGE_COLOR_RGBA_UBYTE);
    icetSetDepthFormat(ICET_IMAGE_DEPTH_FLOAT);
    icetDisable(ICET_COMPOSITE_ONE_BUFFER);
    icetCompositeMode(ICET_COMPOSITE_MODE_Z_BUFFER);
    icetDisable(ICET_ORDERED_COMPOSITE);
  }
  else
  {
    icetSetColorFormat(ICET_IMAGE_COLOR_RGBA_UBYTE);
    icetSetDepthFormat(ICET_IMAGE_DEPTH_NONE);
    icetCompositeMode(ICET_COMPOSITE_MODE_BLEND);
    icetEnable(ICET_ORDERED_COMPOSITE);
    in.Order.assign(order.begin(), order.end());
    icetCompositeOrder(in.Order.data());
  }
  in.Counters.Reset(in.Size);

  const IceTDouble identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  const IceTFloat background[4] = { 0.0f, 0.0f, 0.0f, 0.0f };

  const double t0 = MPI_Wtime();
  // The valid-pixel viewport: the bounding rectangle of this rank's non-empty pixels. ParaView
  // gives IceT the projected bounds of the rank's data instead (a superset of this rectangle);
  // no bounding box is set here, so IceT uses exactly this rectangle.
  IceTInt viewport[4] = { 0, 0, 0, 0 };
  ValidPixelViewport(image, viewport);
  IceTImage out = icetCompositeImage(
    image.Color.data(),
    mode == Mode::Depth ? static_cast<const IceTVoid*>(image.Depth.data()) : nullptr, viewport,
    identity, identity, background);
  const double t1 = MPI_Wtime();

  const IceTEnum e = icetGetError();
  IceTDouble v = 0;
  icetGetDoublev(ICET_BYTES_SENT, &v);
  this->LastIceTBytesSent = v;
  icetGetDoublev(ICET_COMPOSITE_TIME, &v);
  this->LastIceTCompositeTime = v;

  std::uint64_t sent = 0;
  std::uint64_t messages = 0;
  for (int r = 0; r < in.Size; ++r)
  {
    sent += in.Counters.BytesTo[static_cast<std::size_t>(r)];
    messages += in.Counters.MessagesTo[static_cast<std::size_t>(r)];
  }
  std::uint64_t received = 0;
  MPI_Reduce_scatter_block(in.Counters.BytesTo.data(), &received, 1, MPI_UINT64_T, MPI_SUM,
                           in.Comm);

  stats.CompositeSeconds = t1 - t0;
  stats.BytesSent = sent;
  stats.BytesReceived = received;
  stats.MessagesSent = messages;
  stats.PixelsMerged = 0;

  // Every rank must agree on failure; an IceT error on any rank fails the call everywhere.
  int bad = (e != ICET_NO_ERROR) ? 1 : 0;
  if (in.Rank == 0 && !bad)
  {
    if (icetImageIsNull(out) || icetImageGetWidth(out) != in.Width ||
        icetImageGetHeight(out) != in.Height)
    {
      bad = 2;
    }
  }
  int anyBad = 0;
  MPI_Allreduce(&bad, &anyBad, 1, MPI_INT, MPI_MAX, in.Comm);
  if (anyBad)
  {
    if (error)
    {
      *error = (anyBad == 1) ? std::string("IceT composite failed: ") + IceTErrorName(e)
                             : std::string("IceT returned no full-size image on rank 0");
    }
    return false;
  }
  if (in.Rank == 0 && result)
  {
    result->Resize(in.Width, in.Height, false);
    std::memcpy(result->Color.data(), icetImageGetColorcub(out),
                static_cast<std::size_t>(in.Width) * in.Height * 4);
    result->ComputeSpan();
  }
  return true;
}

} // namespace bench
} // namespace paraviz
