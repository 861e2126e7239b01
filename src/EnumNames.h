// ParaViz core: one way to name the values of an enum and to read the names back (the
// compositor, exchange, balance, partition source and statistic type words).
#ifndef paraviz_EnumNames_h
#define paraviz_EnumNames_h

#include <cstddef>
#include <string>

namespace paraviz
{

/// One row of a name table: a value and the word for it.
template <typename Enum>
struct EnumName
{
  Enum Value;
  const char* Name;
};

/// The word of `value` in `table`; `fallback` when the table has no row for it.
template <typename Enum, std::size_t N>
const char* NameIn(const EnumName<Enum> (&table)[N], Enum value, const char* fallback)
{
  for (const EnumName<Enum>& row : table)
  {
    if (row.Value == value)
    {
      return row.Name;
    }
  }
  return fallback;
}

/// The value whose word in `table` is `name`; false (value unchanged) when none is.
template <typename Enum, std::size_t N>
bool ParseIn(const EnumName<Enum> (&table)[N], const std::string& name, Enum& value)
{
  for (const EnumName<Enum>& row : table)
  {
    if (name == row.Name)
    {
      value = row.Value;
      return true;
    }
  }
  return false;
}

} // namespace paraviz

#endif
