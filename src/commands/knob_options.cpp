#include "pvr/commands/knob_options.hpp"

namespace pvr {
namespace {

std::string choice_list(const std::vector<std::string>& choices) {
  std::string list;
  for (const std::string& c : choices) {
    list += list.empty() ? '{' : ',';
    list += c;
  }
  return list + "}";
}

}  // namespace

void KnobOptions::add_entry(const std::string& name, const std::string& help, KnobKind kind,
                            const std::string& cli_flag, int values, bool required, bool positional,
                            const std::vector<std::string>& choices, const std::string& default_text,
                            const std::string& group) {
  if (auto it = entries_.find(name); it != entries_.end()) {
    // Two kinds of data share the name (--ert, --balance): one option, both helps.
    Entry& e = it->second;
    if (help != e.help) e.option->description(e.help + "; " + help);
    if (choices != e.choices) {  // each kind's parser checks its own
      for (const std::string& c : choices) e.choices.push_back(c);
      e.option->type_name(choice_list(e.choices));
    }
    if (default_text != e.option->get_default_str()) e.option->default_str("");
    return;
  }
  Entry& e = entries_[name];
  e.cli_flag = cli_flag, e.choices = choices, e.help = help;
  const std::string spelled = positional ? name : "--" + name;
  if (!cli_flag.empty()) {
    e.option = command_->add_flag(spelled, help);
  } else {
    // One word binds a string: CLI11 then reports a stray word as not expected, not as a second value.
    e.option = values == 1 ? command_->add_option(spelled, e.value, help)
                           : command_->add_option(spelled, e.values, help)->expected(values);
    if (!choices.empty()) e.option->type_name(choice_list(choices));  // the knob's parser refuses the others
    else if (kind == KnobKind::Real) e.option->type_name("FLOAT");
    else if (kind == KnobKind::Integer) e.option->type_name("INT");
    if (!default_text.empty() && !required && !positional && values == 1) e.option->default_str(default_text);
  }
  if (required) e.option->required();
  if (!group.empty()) e.option->group(group);
}

bool KnobOptions::given(const std::string& name) const {
  const auto it = entries_.find(name);
  return it != entries_.end() && it->second.option->count() > 0;
}

std::string KnobOptions::text(const std::string& name) const {
  const Entry& e = entries_.at(name);
  if (!e.cli_flag.empty()) return e.cli_flag;
  if (e.values.empty()) return e.value;
  std::string joined;
  for (const std::string& v : e.values) {
    if (!joined.empty()) joined += ' ';
    joined += v;
  }
  return joined;
}

void KnobOptions::refuse_others(const std::set<std::string>& names, const std::string& why) const {
  for (const auto& [name, e] : entries_)
    if (e.option->count() > 0 && !names.count(name)) throw InputError(e.option->get_name() + " " + why);
}

}  // namespace pvr
