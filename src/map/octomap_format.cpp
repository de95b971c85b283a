#include "map/octomap_format.hpp"

#include <bit>
#include <cmath>
#include <optional>
#include <vector>

#include "tava/core/error.hpp"
#include "tava/io/line_reader.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

// What OctoMap writes as the first line of each kind of file (AbstractOcTree::fileHeader and
// AbstractOccupancyOcTree::binaryFileHeader); liboctomap matches it as a prefix.
constexpr std::string_view kBinaryMagic = "# Octomap OcTree binary file";
constexpr std::string_view kFullTreeMagic = "# Octomap OcTree file";

// A tree finer than a micrometre or coarser than a kilometre is a units mistake.
constexpr double kMinResolution = 1e-6;
constexpr double kMaxResolution = 1e3;

struct OctomapHeader {
  std::optional<std::string_view> id;
  std::optional<std::uint64_t> size;
  std::optional<double> resolution;
  int data_line = 0;
  std::size_t data_offset = 0;
};

void check_magic(LineReader& reader, OctomapEncoding encoding) {
  const std::optional<TextLine> first = reader.next();
  const std::string_view text = first ? first->text : std::string_view();
  const std::string_view expected =
      encoding == OctomapEncoding::kBinary ? kBinaryMagic : kFullTreeMagic;
  if (text.starts_with(expected)) {
    return;
  }
  if (encoding == OctomapEncoding::kBinary && text.starts_with(kFullTreeMagic)) {
    reader.fail(1, "this is a full-tree OctoMap file (.ot), not a binary one (.bt)");
  }
  if (encoding == OctomapEncoding::kFullTree && text.starts_with(kBinaryMagic)) {
    reader.fail(1, "this is a binary OctoMap file (.bt), not a full-tree one (.ot)");
  }
  reader.fail(
      1, "not an OctoMap file: the first line must start with '" + std::string(expected) + "'");
}

OctomapHeader read_header(LineReader& reader) {
  OctomapHeader header;
  std::vector<std::string_view> words;
  while (const std::optional<TextLine> line = reader.next_content('#')) {
    split_words(line->text, words);
    const auto fail = [&](const std::string& message) { reader.fail(line->number, message); };
    if (words.front() == "data") {
      if (words.size() != 1) {
        fail("'data' must stand alone on its line");
      }
      header.data_line = line->number;
      header.data_offset = reader.offset();
      return header;
    }
    const std::string_view key = words.front();
    if (key != "id" && key != "size" && key != "res") {
      fail("unknown header key " + quoted(key) + " (expected id, size, res or data)");
    }
    if (words.size() != 2) {
      fail(std::string(key) + " takes one value");
    }
    const std::string_view value = words[1];
    if ((key == "id" && header.id) || (key == "size" && header.size) ||
        (key == "res" && header.resolution)) {
      fail(std::string(key) + " appears twice");
    }
    if (key == "id") {
      // "1" is the id of OcTree files from before OctoMap 1.0; liboctomap reads it as OcTree.
      if (value != "OcTree" && value != "1") {
        fail("id " + quoted(value) + ": only OcTree maps are supported");
      }
      header.id = value;
    } else if (key == "size") {
      header.size = parse_unsigned(value);
      if (!header.size || *header.size > kMaxOctreeNodes) {
        fail("size " + quoted(value) + " is not a node count up to " +
             std::to_string(kMaxOctreeNodes));
      }
    } else {
      header.resolution = parse_real(value);
      if (!header.resolution || !(*header.resolution >= kMinResolution) ||
          !(*header.resolution <= kMaxResolution)) {
        fail("res " + quoted(value) + " is not a resolution in metres from 1e-6 to 1000");
      }
    }
  }
  reader.fail(reader.last_line_number(), "the header ends without a 'data' line");
}

// Walks the tree in the order liboctomap reads it, counting nodes and checking every read.
class TreeWalker {
 public:
  TreeWalker(std::string_view bytes, std::size_t start, std::uint64_t expected_nodes,
             const LineReader& reader, int data_line)
      : bytes_(bytes),
        offset_(start),
        expected_nodes_(expected_nodes),
        reader_(reader),
        data_line_(data_line) {}

  // Returns the offset just past the tree.
  std::size_t walk(OctomapEncoding encoding) {
    nodes_ = 1;  // the root
    if (encoding == OctomapEncoding::kBinary) {
      walk_binary_inner_node(0);
    } else {
      walk_full_node(0);
    }
    if (nodes_ != expected_nodes_) {
      fail("the tree has " + std::to_string(nodes_) + " nodes, the header's size says " +
           std::to_string(expected_nodes_));
    }
    return offset_;
  }

 private:
  std::string_view take(std::size_t count, const char* what) {
    if (count > bytes_.size() - offset_) {
      fail(std::string("file ends inside ") + what + " (truncated)");
    }
    const std::string_view taken = bytes_.substr(offset_, count);
    offset_ += count;
    return taken;
  }

  void add_node() {
    if (++nodes_ > expected_nodes_) {
      fail("more nodes than the header's size of " + std::to_string(expected_nodes_));
    }
  }

  void check_child_depth(int child_depth, std::size_t node_at) const {
    if (child_depth > kOctreeDepth) {
      fail_at(node_at, "the tree is deeper than " + std::to_string(kOctreeDepth) + " levels");
    }
  }

  // .bt: per inner node two bytes, two bits per child (children 0-3 in the first byte, lowest
  // bits first): 0 no child, 1 free leaf, 2 occupied leaf, 3 inner node. The bytes of the
  // inner children follow, depth first.
  void walk_binary_inner_node(int depth) {
    const std::size_t node_at = offset_;
    const std::string_view child_bits = take(2, "a node's child bits");
    if (child_bits[0] == 0 && child_bits[1] == 0) {
      fail_at(node_at, "an inner node has no children");
    }
    int inner_children = 0;
    for (int child = 0; child < 8; ++child) {
      const auto byte = static_cast<unsigned char>(child_bits[child / 4]);
      const unsigned pair = (static_cast<unsigned>(byte) >> (2 * (child % 4))) & 3U;
      if (pair != 0) {
        add_node();
      }
      inner_children += pair == 3 ? 1 : 0;
    }
    if (inner_children > 0) {
      check_child_depth(depth + 2, node_at);  // an inner child at depth + 1 has children
    }
    for (int i = 0; i < inner_children; ++i) {
      walk_binary_inner_node(depth + 1);
    }
  }

  // .ot: per node a little-endian float log-odds, then a byte with one bit per child; the
  // children follow, depth first.
  void walk_full_node(int depth) {
    const std::size_t node_at = offset_;
    std::uint32_t bits = 0;
    for (const char byte : take(4, "a node's log-odds")) {
      bits = (bits >> 8U) | (std::uint32_t{static_cast<unsigned char>(byte)} << 24U);
    }
    if (!std::isfinite(std::bit_cast<float>(bits))) {
      fail_at(node_at, "a node's log-odds is not a finite number");
    }
    const auto children =
        static_cast<unsigned>(static_cast<unsigned char>(take(1, "a node's child flags").front()));
    if (children != 0) {
      check_child_depth(depth + 1, node_at);
    }
    for (unsigned child = 0; child < 8; ++child) {
      if (((children >> child) & 1U) != 0) {
        add_node();
        walk_full_node(depth + 1);
      }
    }
  }

  [[noreturn]] void fail(const std::string& message) const { fail_at(offset_, message); }
  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const {
    reader_.fail(data_line_, "tree data at byte offset " + std::to_string(offset) + ": " + message);
  }

  std::string_view bytes_;
  std::size_t offset_;
  std::uint64_t expected_nodes_;
  const LineReader& reader_;
  int data_line_;
  std::uint64_t nodes_ = 0;
};

}  // namespace

OctomapLayout check_octomap_bytes(std::string_view bytes, OctomapEncoding encoding,
                                  const std::string& source) {
  if (bytes.empty()) {
    throw InputError(source, "empty file");
  }
  LineReader reader(bytes, source);
  check_magic(reader, encoding);
  const OctomapHeader header = read_header(reader);
  const auto missing = [&](const char* key) {
    reader.fail(header.data_line, std::string("the header has no '") + key + "' line");
  };
  if (!header.id) {
    missing("id");
  }
  if (!header.size) {
    missing("size");
  }
  if (!header.resolution) {
    missing("res");
  }
  OctomapLayout layout;
  layout.encoding = encoding;
  layout.resolution = *header.resolution;
  layout.node_count = *header.size;
  std::size_t tree_end = header.data_offset;
  if (layout.node_count > 0) {
    tree_end = TreeWalker(bytes, header.data_offset, layout.node_count, reader, header.data_line)
                   .walk(encoding);
  }
  if (tree_end != bytes.size()) {
    reader.fail(header.data_line, std::to_string(bytes.size() - tree_end) +
                                      " bytes after the tree, from byte offset " +
                                      std::to_string(tree_end));
  }
  layout.tree_bytes = bytes.substr(header.data_offset, tree_end - header.data_offset);
  return layout;
}

}  // namespace tava
