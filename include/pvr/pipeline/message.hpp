#pragma once
// Typed MPI messages between pipeline ranks: a tag per message kind and a
// byte payload written and read field by field (core/byte_buffer.hpp), whose
// readers check every length against what is left before using it.
#include <cstdint>

#include "pvr/core/byte_buffer.hpp"

namespace pvr {

enum MessageTag : int {
  kTagAction = 1,       // master -> every rank: an action id and its arguments
  kTagBlock = 2,        // master/cache -> every rank: the trees; -> renderer: a step's leaf (its slot first)
  kTagSubImage = 3,     // renderer/compositor -> compositor: a node's sub-image of a frame
  kTagToken = 4,        // compositor/collector -> child: permission to send more sub-images
  kTagBand = 5,         // compositing root -> collector: a frame's band as RGB8
  kTagFrameDone = 6,    // collector -> master: a frame is complete
  kTagReport = 7,       // every rank -> master at the end: its performance record (JSON)
  kTagFragment = 8,     // renderer -> renderer of its cluster: a frame's fragments in that one's region
  kTagRepartition = 9,  // data-reading rank -> master: a series' step cannot keep the partition (its mesh changed)
  kTagTrees = 10,       // the partitioning rank -> every rank: the BSP trees (before any leaf can be used)
};

// Every message but actions also carries the configuration generation it
// belongs to, in its MPI tag: a rank can then drop what a previous
// configuration left in flight and hold back what overtook a new Configure.
inline constexpr int kTagKinds = 16;
inline constexpr std::uint32_t kGenerations = 1024;  // tags stay below MPI's guaranteed 32767
inline int make_tag(int kind, std::uint32_t generation) { return kind + kTagKinds * int(generation % kGenerations); }
inline int tag_kind(int tag) { return tag % kTagKinds; }
inline std::uint32_t tag_generation(int tag) { return std::uint32_t(tag / kTagKinds); }

}  // namespace pvr
