#pragma once
// The command line's side of the knob tables (core/knob_table.hpp): every
// kCli knob of the tables a command takes becomes an option of its
// subcommand, with the table's help, choices and default; once parsed, the
// options given are applied to the structs the job uses, in their tables'
// order, through the knobs' own parsers.
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

#include "pvr/core/knob_table.hpp"

namespace pvr {

class KnobOptions {
 public:
  explicit KnobOptions(CLI::App* command) : command_(command) {}

  // Registers the table's command-line knobs (a name two tables share is one
  // option, its help joined), in the --help group `group`.
  template <class S>
  void add(const KnobTable<S>& table, const std::string& group = "") {
    const S defaults{};
    for (const Knob<S>& k : table.knobs())
      if (k.in(kCli)) add_option(k, k.text ? k.text(defaults) : std::string(), group);
  }

  // Whether the option NAME ("step") was given, and its text (a flag's: what it stands for).
  bool given(const std::string& name) const;
  std::string text(const std::string& name) const;

  // Sets every given option of the table on s, in the table's order.
  template <class S>
  void apply(const KnobTable<S>& table, std::type_identity_t<S>& s) const {
    for (const Knob<S>& k : table.knobs())
      if (k.in(kCli) && given(k.name)) k.set(s, text(k.name), Spelling{k.option(false), false});
  }

  // Throws InputError "--NAME WHY" for the first option given that none of
  // `names` holds (the options of another kind of data).
  void refuse_others(const std::set<std::string>& names, const std::string& why) const;

 private:
  struct Entry {
    CLI::Option* option = nullptr;
    std::string cli_flag;             // a flag's text
    std::string value;                // what was given: one word,
    std::vector<std::string> values;  // or several (cli_values > 1)
    std::vector<std::string> choices;
    std::string help;
  };
  template <class S>
  void add_option(const Knob<S>& k, const std::string& default_text, const std::string& group) {
    add_entry(k.name, k.help, k.kind, k.cli_flag, k.cli_values, k.required, k.positional, k.choices, default_text,
              group);
  }
  void add_entry(const std::string& name, const std::string& help, KnobKind kind, const std::string& cli_flag,
                 int values, bool required, bool positional, const std::vector<std::string>& choices,
                 const std::string& default_text, const std::string& group);

  CLI::App* command_;
  std::map<std::string, Entry> entries_;
};

// The names of the table's command-line knobs.
template <class S>
std::set<std::string> cli_knob_names(const KnobTable<S>& table) {
  std::set<std::string> names;
  for (const Knob<S>& k : table.knobs())
    if (k.in(kCli)) names.insert(k.name);
  return names;
}

}  // namespace pvr
