#pragma once
// Each knob of a job, declared once (DESIGN: "each knob is declared once"): its
// name and help, how its text is parsed and checked, the member it sets, its
// wire form and its key in --stats. The command line (commands/), pvrsh's
// `set` and `tin` (session/), the scenes' Configure messages (scenes/,
// pipeline/actions) and the stats writers all read these tables, so adding a
// knob touches its table and the code that uses the value, nothing else.
//
// A table lists the knobs of one struct (VolumeRenderSettings, FrameJob, ...)
// in their wire order. A struct that holds others (a session's settings, a
// scene's) lifts their tables into its own with KnobTable::lift.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "pvr/core/byte_buffer.hpp"
#include "pvr/core/enum_names.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"

namespace pvr {

// How a front end spells an option, and phrases its refusals:
//   the command line  --step: expected a positive number of voxels, found 'x'
//                     --exp: expected exact or taylor, found 'x'
//   pvrsh (Tcl)       expected a positive number of voxels for -step but got "x"
//                     -exp: bad value "x": must be exact or taylor
struct Spelling {
  std::string option;  // "--step" or "-step"
  bool tcl = false;

  InputError refuse(const std::string& expected, const std::string& text) const;
  InputError refuse_choice(const std::vector<std::string>& choices, const std::string& text) const;
};

// Tcl's phrasing of a choice: "a", "a or b", "a, b, or c".
std::string tcl_choice_list(const std::vector<std::string>& items);
// The command line's: "a", "a or b", "a, b or c".
std::string cli_choice_list(const std::vector<std::string>& items);

// Where a knob is offered: on the command line, in sessions (pvrsh), and on the
// pipeline's wire (the Configure action) in its table's order.
enum KnobPlace : unsigned { kCli = 1u, kSession = 2u, kWire = 4u };
inline constexpr unsigned kEverywhere = kCli | kSession | kWire;

enum class KnobKind { Real, Integer, Choice, Boolean, Text, Other };

// What a table's builders take: the knob's words.
struct KnobSpec {
  const char* name;        // "step": --step on the command line, -step in sessions
  const char* help;        // one line, for --help and pvrsh's option list
  const char* stats = "";  // its key in --stats' settings; "" for none
  unsigned places = kEverywhere;
  const char* session_name = "";  // its name in sessions where that differs ("imagesz")
  const char* expected = "";      // what a valid value is, where the kind's phrase is not enough
  const char* cli_flag = "";      // a command-line flag (no value) standing for this text ("on")
  int cli_values = 1;             // the words it takes on the command line (--rotate X,Y,Z S,E:N: 2)
  bool required = false;          // the command line refuses to run without it
  bool positional = false;        // the command line's positional argument (the dataset)
};

template <class S>
struct Knob {
  std::string name, help, stats_key, session_name, expected, cli_flag;
  unsigned places = kEverywhere;
  int cli_values = 1;
  bool required = false, positional = false;
  KnobKind kind = KnobKind::Other;
  std::vector<std::string> choices;  // Choice: the spellings; Boolean: true's, then false's
  // Parses, checks and stores the option's text; throws the spelling's InputError.
  std::function<void(S&, const std::string& text, const Spelling&)> set;
  // The value as the option spells it (the command line's default, pvrsh's list).
  std::function<std::string(const S&)> text;
  // Throws InputError when the member's value is out of range (settings made in code).
  std::function<void(const S&)> check;
  std::function<void(ByteWriter&, const S&)> put;
  std::function<void(ByteReader&, S&)> get;
  std::function<nlohmann::json(const S&)> stats;

  bool in(unsigned place) const { return (places & place) != 0; }
  std::string option(bool session) const {
    return session ? "-" + (session_name.empty() ? name : session_name) : "--" + name;
  }
};

namespace knob_detail {

// A knob's member: a pointer to a data member, or a lens returning a reference.
template <class S, class M>
decltype(auto) member(S& s, const M& m) {
  return std::invoke(m, s);
}
template <class S, class M>
using MemberType = std::remove_cvref_t<decltype(std::invoke(std::declval<const M&>(), std::declval<S&>()))>;

template <class T>
void put(ByteWriter& w, const T& v) {
  if constexpr (std::is_same_v<T, std::string>) w.put_string(v);
  else if constexpr (std::is_same_v<T, bool>) w.put<std::uint8_t>(v ? 1 : 0);
  else if constexpr (std::is_integral_v<T> && sizeof(T) <= 4) w.put<std::int32_t>(std::int32_t(v));
  else w.put(v);
}
template <class T>
T get(ByteReader& r) {
  if constexpr (std::is_same_v<T, std::string>) return r.get_string();
  else if constexpr (std::is_same_v<T, bool>) return r.get<std::uint8_t>() != 0;
  else if constexpr (std::is_integral_v<T> && sizeof(T) <= 4) return T(r.get<std::int32_t>());
  else return r.get<T>();
}

template <class S>
Knob<S> from_spec(const KnobSpec& spec, KnobKind kind) {
  Knob<S> k;
  k.name = spec.name, k.help = spec.help, k.stats_key = spec.stats, k.session_name = spec.session_name;
  k.expected = spec.expected, k.cli_flag = spec.cli_flag, k.places = spec.places, k.kind = kind;
  k.cli_values = spec.cli_values, k.required = spec.required, k.positional = spec.positional;
  return k;
}

// "ert: expected an early-termination opacity in (0, 1], found 1.5" for settings made in code.
InputError out_of_range(const std::string& name, const std::string& expected, const std::string& value);

}  // namespace knob_detail

// The interval a real knob's value lies in.
struct RealRange {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  // "a positive number", "a non-negative number", "a number in (0, 1]".
  std::string phrase() const;
};
inline constexpr RealRange kPositive{0.0, std::numeric_limits<double>::infinity(), true, false};
inline constexpr RealRange kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false};

// Builders of the usual kinds; `member` is &S::field or a lens [](auto& s) -> auto& { ... }.
template <class S, class M>
Knob<S> real_knob(const KnobSpec& spec, M member, RealRange range) {
  using T = knob_detail::MemberType<S, M>;
  Knob<S> k = knob_detail::from_spec<S>(spec, KnobKind::Real);
  const std::string expected = *spec.expected ? spec.expected : range.phrase();
  k.expected = expected;
  k.set = [member, range, expected](S& s, const std::string& text, const Spelling& sp) {
    const auto v = parse_finite_real(text);
    if (!v || !range.contains(*v)) throw sp.refuse(expected, text);
    knob_detail::member(s, member) = T(*v);
  };
  k.text = [member](const S& s) { return format_real(double(knob_detail::member(s, member))); };
  k.check = [member, range, expected, name = k.name](const S& s) {
    const double v = double(knob_detail::member(s, member));
    if (!range.contains(v)) throw knob_detail::out_of_range(name, expected, format_real(v));
  };
  k.put = [member](ByteWriter& w, const S& s) { knob_detail::put(w, knob_detail::member(s, member)); };
  k.get = [member](ByteReader& r, S& s) { knob_detail::member(s, member) = knob_detail::get<T>(r); };
  k.stats = [member](const S& s) { return nlohmann::json(knob_detail::member(s, member)); };
  return k;
}

template <class S, class M>
Knob<S> integer_knob(const KnobSpec& spec, M member, long long lo, long long hi) {
  using T = knob_detail::MemberType<S, M>;
  Knob<S> k = knob_detail::from_spec<S>(spec, KnobKind::Integer);
  const std::string expected =
      *spec.expected ? spec.expected : "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
  k.expected = expected;
  k.set = [member, lo, hi, expected](S& s, const std::string& text, const Spelling& sp) {
    const auto v = parse_integer(text);
    if (!v || *v < lo || *v > hi) throw sp.refuse(expected, text);
    knob_detail::member(s, member) = T(*v);
  };
  k.text = [member](const S& s) { return std::to_string(knob_detail::member(s, member)); };
  k.check = [member, lo, hi, expected, name = k.name](const S& s) {
    const auto v = (long long)knob_detail::member(s, member);
    if (v < lo || v > hi) throw knob_detail::out_of_range(name, expected, std::to_string(v));
  };
  k.put = [member](ByteWriter& w, const S& s) { knob_detail::put(w, knob_detail::member(s, member)); };
  k.get = [member](ByteReader& r, S& s) { knob_detail::member(s, member) = knob_detail::get<T>(r); };
  k.stats = [member](const S& s) { return nlohmann::json(knob_detail::member(s, member)); };
  return k;
}

template <class S, class M, class E, std::size_t N>
Knob<S> choice_knob(const KnobSpec& spec, M member, const EnumNames<E, N>& names) {
  Knob<S> k = knob_detail::from_spec<S>(spec, KnobKind::Choice);
  k.choices = names.names();
  k.set = [member, &names](S& s, const std::string& text, const Spelling& sp) {
    if (!names.contains(text)) throw sp.refuse_choice(names.names(), text);
    knob_detail::member(s, member) = names.parse(text, sp.option);
  };
  k.text = [member, &names](const S& s) { return names.name(knob_detail::member(s, member)); };
  k.check = [](const S&) {};
  k.put = [member](ByteWriter& w, const S& s) { w.put<std::int32_t>(std::int32_t(knob_detail::member(s, member))); };
  k.get = [member, &names](ByteReader& r, S& s) { knob_detail::member(s, member) = r.get_enum(names); };
  k.stats = [member, &names](const S& s) { return nlohmann::json(names.name(knob_detail::member(s, member))); };
  return k;
}

// A switch spelled `spellings` (true's, then false's): "on"/"off" in `set`, "1"/"0" in `tin`.
template <class S, class M>
Knob<S> boolean_knob(const KnobSpec& spec, M member, std::vector<std::string> spellings = {"on", "off"}) {
  Knob<S> k = knob_detail::from_spec<S>(spec, KnobKind::Boolean);
  k.choices = spellings;
  k.set = [member, spellings](S& s, const std::string& text, const Spelling& sp) {
    if (text != spellings[0] && text != spellings[1]) throw sp.refuse_choice(spellings, text);
    knob_detail::member(s, member) = text == spellings[0];
  };
  k.text = [member, spellings](const S& s) { return spellings[knob_detail::member(s, member) ? 0 : 1]; };
  k.check = [](const S&) {};
  k.put = [member](ByteWriter& w, const S& s) { knob_detail::put(w, bool(knob_detail::member(s, member))); };
  k.get = [member](ByteReader& r, S& s) { knob_detail::member(s, member) = knob_detail::get<bool>(r); };
  k.stats = [member](const S& s) { return nlohmann::json(bool(knob_detail::member(s, member))); };
  return k;
}

// Text stored as given, or as `accept` makes it (which may refuse it with the spelling's error).
template <class S, class M>
Knob<S> text_knob(const KnobSpec& spec, M member,
                  std::function<std::string(const std::string&, const Spelling&)> accept = {}) {
  Knob<S> k = knob_detail::from_spec<S>(spec, KnobKind::Text);
  k.set = [member, accept](S& s, const std::string& text, const Spelling& sp) {
    knob_detail::member(s, member) = accept ? accept(text, sp) : text;
  };
  k.text = [member](const S& s) { return std::string(knob_detail::member(s, member)); };
  k.check = [](const S&) {};
  k.put = [member](ByteWriter& w, const S& s) { w.put_string(knob_detail::member(s, member)); };
  k.get = [member](ByteReader& r, S& s) { knob_detail::member(s, member) = r.get_string(); };
  k.stats = [member](const S& s) { return nlohmann::json(knob_detail::member(s, member)); };
  return k;
}

// A knob whose value is made of others or parsed by a parser of its own: the
// caller fills set, text and (for the wire) put and get; check passes.
template <class S>
Knob<S> other_knob(const KnobSpec& spec) {
  Knob<S> k = knob_detail::from_spec<S>(spec, KnobKind::Other);
  k.check = [](const S&) {};
  return k;
}

template <class S>
class KnobTable {
 public:
  KnobTable() = default;
  explicit KnobTable(std::vector<Knob<S>> knobs) : knobs_(std::move(knobs)) {}

  KnobTable& add(Knob<S> k) {
    knobs_.push_back(std::move(k));
    return *this;
  }
  // Another struct's knobs, reached from S through `lens` (&S::settings or a
  // lambda returning a reference), as knobs of S.
  template <class Inner, class Lens>
  KnobTable& lift(const KnobTable<Inner>& inner, Lens lens) {
    for (const Knob<Inner>& k : inner.knobs()) knobs_.push_back(lift_one(k, lens));
    return *this;
  }
  // One knob of another struct, as a knob of S.
  template <class Inner, class Lens>
  static Knob<S> lift_one(const Knob<Inner>& k, Lens lens) {
    Knob<S> o;
    o.name = k.name, o.help = k.help, o.stats_key = k.stats_key, o.session_name = k.session_name;
    o.expected = k.expected, o.cli_flag = k.cli_flag, o.places = k.places, o.kind = k.kind, o.choices = k.choices;
    o.cli_values = k.cli_values, o.required = k.required, o.positional = k.positional;
    if (k.set)
      o.set = [k, lens](S& s, const std::string& t, const Spelling& sp) { k.set(std::invoke(lens, s), t, sp); };
    if (k.text) o.text = [k, lens](const S& s) { return k.text(std::invoke(lens, s)); };
    if (k.check) o.check = [k, lens](const S& s) { k.check(std::invoke(lens, s)); };
    if (k.put) o.put = [k, lens](ByteWriter& w, const S& s) { k.put(w, std::invoke(lens, s)); };
    if (k.get) o.get = [k, lens](ByteReader& r, S& s) { k.get(r, std::invoke(lens, s)); };
    if (k.stats) o.stats = [k, lens](const S& s) { return k.stats(std::invoke(lens, s)); };
    return o;
  }

  const std::vector<Knob<S>>& knobs() const { return knobs_; }
  // The knob an option names ("step"), by its command-line or session name; null when none.
  const Knob<S>* find(const std::string& name, bool session = false) const {
    for (const Knob<S>& k : knobs_) {
      const std::string& n = session && !k.session_name.empty() ? k.session_name : k.name;
      if (n == name) return &k;
    }
    return nullptr;
  }

  // The wire form: every kWire knob, in the table's order.
  void encode(ByteWriter& w, const S& s) const {
    for (const Knob<S>& k : knobs_)
      if (k.in(kWire)) k.put(w, s);
  }
  void decode(ByteReader& r, S& s) const {
    for (const Knob<S>& k : knobs_)
      if (k.in(kWire)) k.get(r, s);
  }
  // {stats key: value} of the knobs that have one.
  nlohmann::json stats(const S& s) const {
    nlohmann::json out = nlohmann::json::object();
    for (const Knob<S>& k : knobs_)
      if (!k.stats_key.empty()) out[k.stats_key] = k.stats(s);
    return out;
  }
  // Throws InputError for the first knob out of its range.
  void check(const S& s) const {
    for (const Knob<S>& k : knobs_) k.check(s);
  }

 private:
  std::vector<Knob<S>> knobs_;
};

}  // namespace pvr
