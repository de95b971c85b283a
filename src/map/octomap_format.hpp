// The byte layout of OctoMap files, checked without liboctomap: liboctomap trusts its input
// and on a damaged tree reads garbage, recurses without end or allocates without bound, so no
// byte reaches it before this check has walked the whole tree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace tava {

enum class OctomapEncoding {
  kBinary,    // .bt: two bytes of child bits per inner node, occupied or free leaves
  kFullTree,  // .ot: every node's float log-odds and a byte of child flags
};

// OcTree's fixed depth: a leaf at depth 16 is one voxel of the tree's resolution.
inline constexpr int kOctreeDepth = 16;
// About a gigabyte of liboctomap nodes; maps of whole sites have a few million.
inline constexpr std::uint64_t kMaxOctreeNodes = std::uint64_t{1} << 25;

struct OctomapLayout {
  OctomapEncoding encoding = OctomapEncoding::kBinary;
  double resolution = 0.0;       // metres, finite and positive
  std::uint64_t node_count = 0;  // the header's size, which the tree's node count matches
  std::string_view tree_bytes;   // exactly the bytes of the tree: nothing before or after
};

// Checks the header (magic first line, id OcTree, size, res, data) and walks the tree's bytes:
// complete, no deeper than kOctreeDepth, as many nodes as the header says, nothing after them.
// Throws InputError "source:line: ..." naming the header line, or the data line and a byte
// offset for the tree.
OctomapLayout check_octomap_bytes(std::string_view bytes, OctomapEncoding encoding,
                                  const std::string& source);

}  // namespace tava
