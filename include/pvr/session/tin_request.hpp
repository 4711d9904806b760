#pragma once
// Terrains in sessions (pvrsh's `:s tin`): the TIN request's options into a
// `pvr tin` job, and the job run where the DEM lives with its TINs streamed
// back as TIN_PART frames, then a STATUS with the statistics
// (docs/protocol.md). pvrd runs each request in a child of the session
// process, so a long simplification leaves the session's renders flowing and a
// failing one leaves the session alive.
#include <cstdint>

#include "pvr/net/messages.hpp"
#include "pvr/net/socket.hpp"
#include "pvr/tin/tin_job.hpp"

namespace pvr {

// -dem FILE (required), -epsilon E or -hierarchy E1,E2,..., and the rest of
// tin_knobs()' session knobs but those pvrsh takes itself (-out, -georef; the
// TIN is written where pvrsh runs). Throws InputError for an unknown option or
// a bad value.
TinJob parse_tin_request(const OptionList& options);

// Triangles go out in parts of this many (and each part's new vertices).
inline constexpr std::size_t kTrianglesPerTinPart = 8192;

// Runs the job, sending TIN_PART frames for `request_id` on `out` as its
// triangles are made (and each level's preview as an IMAGE) and, at the end,
// STATUS {"levels": [stats, ...]}. Throws what the job throws (the caller answers with ERROR).
void stream_tin_job(const TinJob& job, Connection& out, std::uint32_t request_id);

}  // namespace pvr
