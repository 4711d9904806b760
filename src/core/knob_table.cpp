#include "pvr/core/knob_table.hpp"

namespace pvr {

std::string tcl_choice_list(const std::vector<std::string>& items) {
  if (items.size() == 2) return items[0] + " or " + items[1];
  std::string list;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) list += i + 1 == items.size() ? ", or " : ", ";
    list += items[i];
  }
  return list;
}

std::string cli_choice_list(const std::vector<std::string>& items) {
  std::string list;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) list += i + 1 == items.size() ? " or " : ", ";
    list += items[i];
  }
  return list;
}

InputError Spelling::refuse(const std::string& expected, const std::string& text) const {
  if (tcl) return InputError("expected " + expected + " for " + option + " but got \"" + text + "\"");
  return InputError(option + ": expected " + expected + ", found '" + text + "'");
}

InputError Spelling::refuse_choice(const std::vector<std::string>& choices, const std::string& text) const {
  if (tcl) return InputError(option + ": bad value \"" + text + "\": must be " + tcl_choice_list(choices));
  return InputError(option + ": expected " + cli_choice_list(choices) + ", found '" + text + "'");
}

std::string RealRange::phrase() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (hi == inf && lo == 0.0) return lo_open ? "a positive number" : "a non-negative number";
  if (hi == inf) return std::string("a number ") + (lo_open ? "above " : "of at least ") + format_real(lo);
  return "a number in " + std::string(lo_open ? "(" : "[") + format_real(lo) + ", " + format_real(hi) +
         (hi_open ? ")" : "]");
}

namespace knob_detail {

InputError out_of_range(const std::string& name, const std::string& expected, const std::string& value) {
  return InputError(name + ": expected " + expected + ", found " + value);
}

}  // namespace knob_detail

}  // namespace pvr
