#pragma once
// One spelling for each value of an option's enum, in one table: to_string,
// parsing (whose error lists the choices), and the list the command line and
// pvrsh's `set` check against all read it, so a spelling exists exactly once.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pvr/core/error.hpp"

namespace pvr {

template <class E>
struct EnumSpelling {
  E value;
  const char* name;
};

template <class E, std::size_t N>
struct EnumNames {
  std::array<EnumSpelling<E>, N> table;

  std::string name(E v) const {
    for (const auto& s : table)
      if (s.value == v) return s.name;
    return "?";
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& s : table) out.push_back(s.name);
    return out;
  }
  // Throws InputError "WHAT: expected a, b or c, found 'x'".
  E parse(const std::string& text, const std::string& what) const {
    std::string choices;
    for (std::size_t i = 0; i < N; ++i) {
      if (text == table[i].name) return table[i].value;
      choices += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(table[i].name);
    }
    throw InputError(what + ": expected " + choices + ", found '" + text + "'");
  }
};

}  // namespace pvr
