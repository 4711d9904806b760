#pragma once
// The knobs the volume and mesh casters share, declared once for both tables:
// early ray termination and the reference mode. A session's `set -ert` sets
// both casters' (session/session_settings).
#include "pvr/core/knob_table.hpp"

namespace pvr {

// Stop a ray once its opacity reaches this; 1 never stops one.
template <class S, class M>
Knob<S> early_termination_knob(M member) {
  return real_knob<S>({.name = "ert",
                       .help = "Early ray termination opacity (1 disables it)",
                       .stats = "ert",
                       .expected = "an early-termination opacity in (0, 1] (1 disables it)"},
                      member, RealRange{0.0, 1.0, true, false});
}

// The high-accuracy twin of the fast path: a flag on the command line, on|off in sessions.
template <class S, class M>
Knob<S> reference_knob(M member, const char* help, unsigned places = kEverywhere) {
  return boolean_knob<S>({.name = "reference", .help = help, .stats = "reference", .places = places, .cli_flag = "on"},
                         member);
}

}  // namespace pvr
