#pragma once
// One spelling for each value of an option's enum, in one table: to_string,
// parsing (whose error lists the choices), the list the command line and
// pvrsh's `set` check against, and the wire's check of a received value all
// read it, so a spelling exists exactly once.
#include <algorithm>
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
  const char* noun;  // what a value is, for messages: "shading", "voxel precision"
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
  bool contains(const std::string& text) const {
    return std::any_of(table.begin(), table.end(), [&](const EnumSpelling<E>& s) { return text == s.name; });
  }
  // The enumerators' values run from lowest() to highest() (the wire checks a received one against them).
  int lowest() const {
    int v = int(table[0].value);
    for (const auto& s : table) v = std::min(v, int(s.value));
    return v;
  }
  int highest() const {
    int v = int(table[0].value);
    for (const auto& s : table) v = std::max(v, int(s.value));
    return v;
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
