// ParaViz core: the names of the compositing words (see CompositeTypes.h).
#include "CompositeTypes.h"

#include "EnumNames.h"

namespace paraviz
{

namespace
{
const EnumName<CompositeMode> CompositeModeNames[] = { { CompositeMode::ParaViz, "ParaViz" },
                                                       { CompositeMode::ZBuffer, "ZBuffer" } };
const EnumName<CompositeExchange> CompositeExchangeNames[] = { { CompositeExchange::Tree, "tree" },
                                                               { CompositeExchange::Swap, "swap" },
                                                               { CompositeExchange::Auto, "auto" },
                                                               { CompositeExchange::Direct,
                                                                 "direct" } };
static_assert(sizeof(CompositeModeNames) / sizeof(CompositeModeNames[0]) == NumberOfCompositeModes,
              "a name for every compositing mode");
static_assert(sizeof(CompositeExchangeNames) / sizeof(CompositeExchangeNames[0]) ==
                NumberOfCompositeExchanges,
              "a name for every exchange");
} // namespace

const char* CompositeModeName(CompositeMode mode)
{
  return NameIn(CompositeModeNames, mode, "unknown");
}

bool ParseCompositeMode(const std::string& name, CompositeMode& mode)
{
  return ParseIn(CompositeModeNames, name, mode);
}

const char* SpanEncodingName(SpanEncoding encoding)
{
  return encoding == SpanEncoding::Runs ? "runs" : "span";
}

const char* CompositeExchangeName(CompositeExchange exchange)
{
  return NameIn(CompositeExchangeNames, exchange, "tree");
}

} // namespace paraviz
