#pragma once
// One way of making a TIN within epsilon, behind one interface, so `pvr tin`
// (tin_job) runs any of them alike: Greedy-Cuts (section 6.2), the greedy
// insertion baseline, and decimation of either one's TIN.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pvr/io/height_field.hpp"
#include "pvr/tin/greedy_cuts.hpp"
#include "pvr/tin/tin_job.hpp"

namespace pvr {

// What making one level's TIN gave.
struct TinMade {
  std::size_t triangles = 0;
  std::size_t vertices = 0;                         // when the method counts them (decimation); else 0
  std::size_t working_bytes = 0;                    // the method's peak memory beyond the DEM
  Feasibility feasibility = Feasibility::Weak;      // what the TIN holds to
  nlohmann::json stats = nlohmann::json::object();  // the method's own --stats keys (operations, ...)
  std::vector<std::string> warnings;                // for the summary line
};

class TinSimplifier {
 public:
  virtual ~TinSimplifier() = default;
  // Makes the level's TIN, each triangle handed to `emit` as it is made.
  // `deadline_seconds`: how long the level may take (decimation stops there).
  virtual TinMade make(const HeightField& dem, const TinOptions& level, double deadline_seconds,
                       const TriangleSink& emit) = 0;
};

// The job's method, its options checked against each other (the start and the
// features; throws InputError).
std::unique_ptr<TinSimplifier> make_tin_simplifier(const TinJob& job, const TinOptions& options);

}  // namespace pvr
