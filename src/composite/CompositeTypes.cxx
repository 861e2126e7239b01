// ParaViz core: the names of the compositing words (see CompositeTypes.h).
#include "CompositeTypes.h"

namespace paraviz
{

namespace
{
/// CompositeModeName() and ParseCompositeMode(), indexed by the enum value.
const char* const CompositeModeNames[NumberOfCompositeModes] = { "ParaViz", "ZBuffer" };
}

const char* CompositeModeName(CompositeMode mode)
{
  const int i = static_cast<int>(mode);
  return i >= 0 && i < NumberOfCompositeModes ? CompositeModeNames[i] : "unknown";
}

bool ParseCompositeMode(const std::string& name, CompositeMode& mode)
{
  for (int i = 0; i < NumberOfCompositeModes; ++i)
  {
    if (name == CompositeModeNames[i])
    {
      mode = static_cast<CompositeMode>(i);
      return true;
    }
  }
  return false;
}

const char* SpanEncodingName(SpanEncoding encoding)
{
  return encoding == SpanEncoding::Runs ? "runs" : "span";
}

const char* CompositeExchangeName(CompositeExchange exchange)
{
  switch (exchange)
  {
    case CompositeExchange::Swap:
      return "swap";
    case CompositeExchange::Direct:
      return "direct";
    case CompositeExchange::Auto:
      return "auto";
    default:
      return "tree";
  }
}

} // namespace paraviz
