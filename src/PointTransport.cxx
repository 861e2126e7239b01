// ParaViz: the all-to-all move of point copies (see PointTransport.h).
#include "PointTransport.h"

#include <algorithm>
#include <climits>
#include <cstring>

namespace paraviz
{
namespace
{
/// The first of `count` tuples in round `j` of `rounds`.
long long Slice(long long count, long long j, long long rounds)
{
  return count * j / rounds;
}
} // namespace

//------------------------------------------------------------------------------
PointTransport::PointTransport(SendList&& sends, int P, MPI_Comm comm, bool localOnly,
                               long long roundBytes)
  : P(P)
  , Comm(comm)
  , LocalOnly(localOnly)
  , RoundBytes(std::max(1LL, roundBytes))
  , SendCounts(P, 0)
  , RecvCounts(P, 0)
  , Start(P + 1, 0)
  , RecvStart(P + 1, 0)
{
  // Order the entries by destination (counting sort, stable).
  for (int o : sends.Dest)
  {
    ++this->SendCounts[o];
  }
  for (int r = 0; r < P; ++r)
  {
    this->Start[r + 1] = this->Start[r] + this->SendCounts[r];
  }
  ReserveHugePages(this->Order, static_cast<size_t>(this->Start[P]));
  ReserveHugePages(this->Ghost, static_cast<size_t>(this->Start[P]));
  this->Order.resize(static_cast<size_t>(this->Start[P]));
  this->Ghost.resize(this->Order.size());
  std::vector<long long> fill(this->Start.begin(), this->Start.end() - 1);
  for (size_t k = 0; k < sends.Dest.size(); ++k)
  {
    const long long slot = fill[sends.Dest[k]]++;
    this->Order[slot] = sends.Source[k];
    this->Ghost[slot] = sends.Ghost[k];
  }
  SendList().Swap(sends);
  if (localOnly)
  {
    this->RecvCounts = this->SendCounts;
  }
  else
  {
    MPI_Alltoall(this->SendCounts.data(), 1, MPI_INT, this->RecvCounts.data(), 1, MPI_INT, comm);
  }
  for (int r = 0; r < P; ++r)
  {
    this->RecvStart[r + 1] = this->RecvStart[r] + this->RecvCounts[r];
  }
  this->OutCount = this->RecvStart[P];
  if (!localOnly)
  {
    // The most tuples any rank sends or receives decides the rounds (the same on every rank).
    long long mine = std::max<long long>(this->Start[P], this->OutCount);
    MPI_Allreduce(&mine, &this->MostTuples, 1, MPI_LONG_LONG, MPI_MAX, comm);
  }
}

//------------------------------------------------------------------------------
void PointTransport::Count(int rank, long long& sent, long long& received) const
{
  for (int r = 0; r < this->P; ++r)
  {
    if (r != rank)
    {
      sent += this->SendCounts[r];
      received += this->RecvCounts[r];
    }
  }
}

//------------------------------------------------------------------------------
bool PointTransport::Fits(size_t rowBytes) const
{
  if (this->LocalOnly)
  {
    return true;
  }
  long long totalRecv = 0;
  long long totalSend = 0;
  for (int r = 0; r < this->P; ++r)
  {
    totalSend += static_cast<long long>(this->SendCounts[r]) * static_cast<long long>(rowBytes);
    totalRecv += static_cast<long long>(this->RecvCounts[r]) * static_cast<long long>(rowBytes);
  }
  int fits = totalSend <= INT_MAX && totalRecv <= INT_MAX ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &fits, 1, MPI_INT, MPI_LAND, this->Comm);
  return fits != 0;
}

//------------------------------------------------------------------------------
void PointTransport::Move(const void* in, void* out, int tupleBytes) const
{
  const char* base = static_cast<const char*>(in);
  const size_t bytes = static_cast<size_t>(tupleBytes);
  this->Send([&](size_t k, char* to) { std::memcpy(to, base + this->Order[k] * bytes, bytes); },
             static_cast<char*>(out), tupleBytes);
}

//------------------------------------------------------------------------------
void PointTransport::MoveGhostFlags(unsigned char* out, unsigned char ghostValue) const
{
  this->Send([&](size_t k, char* to) { *to = static_cast<char>(this->Ghost[k] ? ghostValue : 0); },
             reinterpret_cast<char*>(out), 1);
}

//------------------------------------------------------------------------------
template <typename Pack>
void PointTransport::Send(Pack pack, char* out, int tupleBytes) const
{
  char* recvBase = this->OutCount > 0 ? out : nullptr;
  if (this->LocalOnly)
  {
    for (size_t k = 0; k < this->Order.size(); ++k)
    {
      pack(k, recvBase + k * tupleBytes);
    }
    return;
  }
  const long long rounds =
    std::max(1LL, (this->MostTuples * tupleBytes + this->RoundBytes - 1) / this->RoundBytes);
  std::vector<int> sc(this->P), sd(this->P), rc(this->P), rd(this->P);
  std::vector<char> buffer;
  char dummy = 0;
  for (long long j = 0; j < rounds; ++j)
  {
    int soff = 0;
    for (int r = 0; r < this->P; ++r)
    {
      const long long send = this->SendCounts[r];
      const long long recv = this->RecvCounts[r];
      sc[r] = static_cast<int>((Slice(send, j + 1, rounds) - Slice(send, j, rounds)) * tupleBytes);
      sd[r] = soff;
      soff += sc[r];
      rc[r] = static_cast<int>((Slice(recv, j + 1, rounds) - Slice(recv, j, rounds)) * tupleBytes);
      rd[r] = static_cast<int>((this->RecvStart[r] + Slice(recv, j, rounds)) * tupleBytes);
    }
    buffer.resize(static_cast<size_t>(soff) + 1);
    for (int r = 0; r < this->P; ++r)
    {
      const long long first = this->Start[r] + Slice(this->SendCounts[r], j, rounds);
      for (int i = 0; i * tupleBytes < sc[r]; ++i)
      {
        pack(static_cast<size_t>(first + i), buffer.data() + sd[r] + i * tupleBytes);
      }
    }
    MPI_Alltoallv(buffer.data(), sc.data(), sd.data(), MPI_BYTE, recvBase ? recvBase : &dummy,
                  rc.data(), rd.data(), MPI_BYTE, this->Comm);
  }
}
} // namespace paraviz
